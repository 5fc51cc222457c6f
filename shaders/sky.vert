#version 120
// The sky dome: a sphere around the eye; its vertices are directions times its radius.
varying vec3 v_dir;
void main() {
    v_dir = gl_Vertex.xyz;
    // On the far plane (just inside it), drawn after the opaque scene with a depth test: only the
    // pixels nothing covers are shaded, not the whole screen under the terrain.
    vec4 p = gl_ModelViewProjectionMatrix * gl_Vertex;
    gl_Position = vec4(p.xy, p.w * 0.999999, p.w);
}
