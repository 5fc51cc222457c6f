// Shared by every program of the scene (prepended after each file's #version line).
// Directions are unit vectors; "Eye" ones are in eye space, "Level" ones in the vehicle's level
// frame (east, north and up under it: the sky dome's axes).
uniform vec3 u_sunLevel;
uniform vec3 u_sunEye;
uniform vec3 u_upEye;
uniform vec3 u_sunColour;     // direct sunlight (0 at night)
uniform vec3 u_ambient;       // skylight on a horizontal surface
uniform vec3 u_zenith;
uniform vec3 u_horizonSun;    // horizon under the sun
uniform vec3 u_horizonAway;   // horizon opposite the sun
uniform vec3 u_groundHaze;    // below the horizon, beyond the terrain
uniform float u_fogDensity;   // extinction [1/m] = 3.912 / visibility
uniform float u_night;        // 0 by day, 1 at night
uniform sampler2D u_noise;    // r, g, b, a: 4, 16, 64, 128 cells across

// A cell's random number in [0, 1) from its integer coordinates: the fields' crops and the stars.
// No sin() (llvmpipe makes it a long polynomial). Each coordinate steps through a Weyl sequence
// (irrational steps: the fractions of the golden ratio, sqrt 2 and sqrt 3), then a product that is
// quadratic in each of the three fractions mixes them, and its fast-turning fraction is the number.
// Quadratic in each, so a row of cells is not itself a Weyl sequence (a product linear in each left
// neighbours correlated: r = 0.019). Checked in float32, as here:
// - the 140 x 220 field cells (z = 0): the five crops' shares chi2 4.7 (4 dof), ten bins chi2 11.9
//   (9 dof), neighbour |r| <= 0.005 (one sigma 0.0057), the same crop as a neighbour 20.3 % against
//   20.2 % by chance;
// - the 1.38 M star cells of the upper hemisphere: 0.352 % above the stars' 0.9965 threshold
//   (0.350 % expected; the sin() hash it replaced gave 0.13 %), their brightness uniform within
//   sampling noise, a star's neighbour a star 0.32 % of the time (chance 0.35 %).
float cellHash(vec3 cell) {
    vec3 s = fract(cell * vec3(0.6180340, 0.4142136, 0.7320508));
    float t = (s.x * s.x + s.y + 1.0) * (s.y * s.y + s.z + 1.0) * (s.z * s.z + s.x + 1.0);
    return fract(t * 97.0);
}

// The sky's smooth gradient in a direction: zenith to horizon, warmer towards the sun, the wide
// glow about it (the sky dome's vertex shader; skyColour for the rest).
vec3 skyGradient(vec3 dir, vec3 sun, vec3 up) {
    float e = dot(dir, up);
    float mu = dot(dir, sun);
    float towards = 0.5 + 0.5 * mu;
    vec3 horizon = mix(u_horizonAway, u_horizonSun, towards * towards);
    // Integer powers as products: llvmpipe turns each pow() into a log2 and an exp2 of many
    // instructions.
    float s = 1.0 - clamp(e, 0.0, 1.0);
    float m = max(mu, 0.0);
    float m2 = m * m;
    return mix(u_zenith, horizon, s * s * s) + u_sunColour * (0.10 * m2 * m2 * m2);
}

// The glow close about the sun (m = max(cos of the angle to the sun, 0)), and with withSun its
// disc and halo: too sharp to interpolate over the sky dome's facets.
vec3 sunGlow(float mu, bool withSun) {
    float m = max(mu, 0.0);
    float m2 = m * m;
    float m6 = m2 * m2 * m2;
    float m12 = m6 * m6;
    float m48 = m12 * m12 * m12 * m12;
    vec3 c = u_sunColour * (0.25 * m48);
    if (withSun) {
        float m900 = m48 * m48;                    // m^96
        m900 = m900 * m900 * m900;                 // m^288
        m900 = m900 * m900 * m900 * m12 * m12 * m12;  // m^864 * m^36 = m^900
        c += u_sunColour * (smoothstep(0.99985, 0.99995, mu) * 12.0 + 0.6 * m900);
    }
    return c;
}

// Below the horizon, beyond the terrain: the ground haze, within 3.4 deg of it.
vec3 withGroundHaze(vec3 c, float e) { return mix(c, u_groundHaze, smoothstep(0.0, -0.06, e)); }

// The sky's colour in a direction: zenith to horizon, warmer towards the sun, a glow about it.
vec3 skyColour(vec3 dir, vec3 sun, vec3 up, bool withSun) {
    return withGroundHaze(skyGradient(dir, sun, up) + sunGlow(dot(dir, sun), withSun), dot(dir, up));
}

// Distance fog towards the horizon colour of the view direction (eye space): the colour in rgb,
// the transmittance in a. Computed per vertex: both change slowly across a triangle on screen
// (near ones are clear, far ones small), and the sky colour's powers per pixel cost a fifth of
// llvmpipe's frame at 1280 x 720.
vec4 fogAt(vec3 eyePos) {
    float d = length(eyePos);
    vec3 dir = eyePos / max(d, 1e-3);
    vec3 level = normalize(dir - u_upEye * dot(dir, u_upEye) + u_upEye * 0.02);
    return vec4(skyColour(level, u_sunEye, u_upEye, false), exp(-d * u_fogDensity));
}

vec3 applyFog(vec3 colour, vec4 fog) { return mix(fog.rgb, colour, fog.a); }

// Sun (Lambert) and sky (hemisphere) light on an albedo, eye space.
vec3 lit(vec3 albedo, vec3 n) {
    float ndl = max(dot(n, u_sunEye), 0.0);
    float hemi = 0.5 + 0.5 * dot(n, u_upEye);
    return albedo * (u_sunColour * ndl + u_ambient * (0.45 + 0.55 * hemi));
}

// Colours are kept in display space; a soft shoulder keeps highlights from clipping flat.
vec3 toDisplay(vec3 c) {
    vec3 over = max(c - 0.85, 0.0);
    return clamp(c - over + over / (1.0 + over * 4.0), 0.0, 1.0);
}
