#version 430 core
// Lit shading of the print: a warm, slightly glossy material under a key light from the upper left of the
// camera plus a soft fill, so the face's relief reads clearly.

in vec3 v_normal;
in vec3 v_position;

out vec4 frag_colour;

const vec3 kMaterial = vec3(0.93, 0.80, 0.66);
const vec3 kKeyDirection = normalize(vec3(-0.5, 0.6, 0.65));  // towards the light, view space
const vec3 kFillDirection = normalize(vec3(0.6, -0.2, 0.75));

void main()
{
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(-v_position);
    float key = max(dot(n, kKeyDirection), 0.0);
    float fill = max(dot(n, kFillDirection), 0.0);
    vec3 halfway = normalize(kKeyDirection + to_eye);
    float specular = pow(max(dot(n, halfway), 0.0), 32.0) * 0.25;
    vec3 colour = kMaterial * (0.18 + 0.72 * key + 0.25 * fill) + vec3(specular);
    frag_colour = vec4(pow(colour, vec3(1.0 / 1.1)), 1.0);
}
