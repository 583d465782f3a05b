#version 430 core
// The 3D preview's mesh: positions in millimetres, per-vertex normals; lighting is done in view space.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_normal;    // view space
out vec3 v_position;  // view space

void main()
{
    vec4 p = u_view * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = mat3(u_view) * a_normal;  // the view matrix is a rigid motion
    gl_Position = u_projection * p;
}
