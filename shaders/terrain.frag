#version 120
// Each cover's work is compiled only into the tiles that hold it (terrain_mesh.cpp sets the
// defines per tile): llvmpipe executes both sides of every branch, masked.
#pragma import_defines(HAS_FIELD, HAS_FOREST, HAS_ROCK, HAS_WATER, HAS_AIRFIELD)
varying vec3 v_eyePos;
varying vec4 v_fog;
varying vec4 v_cover;
varying float v_airfield;
varying vec2 v_world;
varying float v_macro;  // terrain.vert
varying vec3 v_light;   // terrain.vert

#ifdef HAS_FIELD
// Fields: a patchwork of rectangles on a slightly rotated grid, with crop rows and hedges.
vec3 fieldColour(vec2 w, vec4 mid, float dist) {
    vec2 r = mat2(0.96, -0.28, 0.28, 0.96) * w + (mid.rg - 0.5) * 60.0;
    vec2 size = vec2(240.0, 150.0);
    vec2 cell = floor(r / size);
    float id = cellHash(vec3(cell, 0.0));
    vec3 crop = id < 0.22 ? vec3(0.66, 0.58, 0.33)      // ripe wheat
              : id < 0.40 ? vec3(0.42, 0.33, 0.22)      // ploughed
              : id < 0.62 ? vec3(0.36, 0.50, 0.18)      // young crop
              : id < 0.80 ? vec3(0.52, 0.54, 0.26)      // barley
              : vec3(0.27, 0.40, 0.15);                  // pasture
    vec2 f = fract(r / size) * size;
    float edge = min(min(f.x, size.x - f.x), min(f.y, size.y - f.y));
    // Crop rows along the field's long side, faded out before they alias.
    float along = id > 0.5 ? r.x : r.y;
    float rows = 0.5 + 0.5 * sin(along * 2.6);
    float rowFade = 1.0 - smoothstep(60.0, 260.0, dist);
    crop *= 1.0 - 0.16 * rows * rowFade;
    return mix(vec3(0.20, 0.28, 0.12), crop, smoothstep(1.5, 5.0, edge));
}
#endif

void main() {
    vec2 w = v_world;
    float dist = length(v_eyePos);
    vec4 mid = texture2D(u_noise, w / 700.0);
    vec4 fine = texture2D(u_noise, w / 40.0);
    float nearF = 1.0 - smoothstep(30.0, 300.0, dist);
    float closeA = texture2D(u_noise, w / 3.0).a;  // grass blades' grain, a few metres around the eye

    // Meadow grass, varying over kilometres and metres.
    vec3 grass = mix(vec3(0.25, 0.34, 0.14), vec3(0.36, 0.40, 0.19), v_macro);
    grass *= 0.86 + 0.28 * mid.b + 0.2 * (fine.a - 0.5) + nearF * 0.25 * (closeA - 0.5);
    vec3 albedo = grass;
#ifdef HAS_AIRFIELD
    if (v_airfield > 0.3) {
        // Mown airfield grass: lighter, with mowing stripes 6 m wide along x.
        vec3 mown = vec3(0.29, 0.40, 0.16) * (0.97 + 0.05 * step(0.5, fract(w.y / 12.0)) + 0.2 * (fine.b - 0.5) + nearF * 0.2 * (closeA - 0.5));
        albedo = mix(grass, mown, smoothstep(0.3, 0.9, v_airfield));
    }
#endif

    float jitter = (mid.b - 0.5) * 0.7 + (fine.g - 0.5) * 0.35;
#ifdef HAS_FIELD
    float wField = smoothstep(0.40, 0.60, v_cover.g + jitter);
    albedo = mix(albedo, fieldColour(w, mid, dist), wField);
#endif
#ifdef HAS_FOREST
    float wForest = smoothstep(0.40, 0.60, v_cover.r + jitter);
    {
        // Forest: dark crowns with bright and shadowed clumps.
        vec4 crowns = texture2D(u_noise, w / 7.0);
        float canopy = mix(0.5, crowns.a * crowns.b * 1.6, 1.0 - smoothstep(200.0, 1500.0, dist));
        vec3 forest = vec3(0.08, 0.16, 0.06) * (0.55 + 0.8 * canopy + 0.3 * mid.g);
        albedo = mix(albedo, forest, wForest);
    }
#endif
#ifdef HAS_ROCK
    float wRock = smoothstep(0.35, 0.65, v_cover.b + jitter);
    {
        vec3 rock = mix(vec3(0.42, 0.40, 0.37), vec3(0.58, 0.55, 0.50), fine.g) * (0.8 + 0.35 * mid.a);
        albedo = mix(albedo, rock, wRock);
    }
#endif

    vec3 c = albedo * v_light;
#ifdef HAS_WATER
    float wWater = smoothstep(0.45, 0.55, v_cover.a + jitter * 0.3);
    {
        // Water: dark body, sky reflected by Fresnel, a glint of the sun, small ripples.
        vec3 v = normalize(-v_eyePos);
        vec3 wn = normalize(u_upEye + 0.03 * (fine.r - 0.5) * vec3(1.0, 0.0, 0.0) + 0.03 * (fine.g - 0.5) * vec3(0.0, 0.0, 1.0));
        float cosv = max(dot(v, wn), 0.0);
        float fresnel = 0.02 + 0.98 * pow(1.0 - cosv, 5.0);
        vec3 refl = reflect(-v, wn);
        vec3 sky = skyColour(refl, u_sunEye, u_upEye, false);
        vec3 water = mix(lit(vec3(0.05, 0.10, 0.12), wn), sky, fresnel);
        water += u_sunColour * pow(max(dot(refl, u_sunEye), 0.0), 300.0) * 2.0;
        c = mix(c, water, wWater);
    }
#endif
    gl_FragColor = vec4(toDisplay(applyFog(c, v_fog)), 1.0);
}
