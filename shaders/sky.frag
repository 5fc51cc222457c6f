#version 120
// STARS is defined by the scene when the night factor is above 0.3 (llvmpipe would run the
// stars' work, masked, on every sky pixel by day too).
#pragma import_defines(STARS)
varying vec3 v_dir;
varying vec3 v_gradient;  // sky.vert

void main() {
    vec3 d = normalize(v_dir);
    vec3 c = withGroundHaze(v_gradient + sunGlow(dot(d, u_sunLevel), true), d.z);
    // Stars at night: sparse cells on the sphere of directions, fading towards the horizon.
#ifdef STARS
    if (d.z > 0.0) {
        vec3 cell = floor(d * 420.0);
        float h = cellHash(cell);
        float star = step(0.9965, h) * (h - 0.9965) / 0.0035;
        c += vec3(star * smoothstep(0.3, 1.0, u_night) * smoothstep(0.0, 0.25, d.z) * 0.9);
    }
#endif
    gl_FragColor = vec4(toDisplay(c), 1.0);
}
