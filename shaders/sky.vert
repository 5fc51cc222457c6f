#version 120
// The sky dome: a sphere around the eye; its vertices are directions times its radius.
varying vec3 v_dir;
void main() {
    v_dir = gl_Vertex.xyz;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
