#version 120
// The heightfield: vertex colour carries the land cover weights (forest, field, rock, water),
// texcoord 0 x the airfield's mown grass; the world xy drive the procedural textures.
varying vec3 v_eyePos;
varying vec3 v_normal;
varying vec4 v_fog;
varying vec4 v_cover;
varying float v_airfield;
varying vec2 v_world;
void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    v_eyePos = eye.xyz;
    v_fog = fogAt(eye.xyz);
    v_normal = gl_NormalMatrix * gl_Normal;
    v_cover = gl_Color;
    v_airfield = gl_MultiTexCoord0.x;
    v_world = gl_Vertex.xy;
    gl_Position = gl_ProjectionMatrix * eye;
}
