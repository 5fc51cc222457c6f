#version 120
// Airfield paint and paving, buildings, trees, the aircraft: vertex colours, lit in eye space.
varying vec3 v_eyePos;
varying vec3 v_normal;
varying vec4 v_fog;
varying vec4 v_colour;
varying vec2 v_noiseUv;
void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    v_eyePos = eye.xyz;
    v_fog = fogAt(eye.xyz);
    v_normal = gl_NormalMatrix * gl_Normal;
    v_colour = gl_Color;
    v_noiseUv = gl_MultiTexCoord0.xy;
    gl_Position = gl_ProjectionMatrix * eye;
}
