#version 120
// The sky dome: a sphere around the eye; its vertices are directions times its radius.
// Its gradient (zenith to horizon, warmer towards the sun, the wide glow) is smooth over the
// dome's 7.5 deg facets and is worked out here, per vertex; sky.frag adds what is sharp.
varying vec3 v_dir;
varying vec3 v_gradient;
void main() {
    v_dir = gl_Vertex.xyz;
    v_gradient = skyGradient(normalize(gl_Vertex.xyz), u_sunLevel, vec3(0.0, 0.0, 1.0));
    // On the far plane (just inside it), drawn after the opaque scene with a depth test: only the
    // pixels nothing covers are shaded, not the whole screen under the terrain.
    vec4 p = gl_ModelViewProjectionMatrix * gl_Vertex;
    gl_Position = vec4(p.xy, p.w * 0.999999, p.w);
}
