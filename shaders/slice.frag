#version 430 core
// One slice of the volume: grey intensities, tinted by what the threshold and the print mask say about each
// voxel, with the crosshair of the other two views. Everything a user changes (slice, threshold, zoom, pan)
// is a uniform, so a change re-renders without uploading anything.
//   exactly 0                             -> neutral grey (outside the scanned region: scan conversion
//                                            leaves it 0; it is not fluid, so it is never tinted)
//   below the threshold                   -> blue (amniotic fluid)
//   in the print mask                     -> amber (what will print)
//   above the threshold, not in the mask  -> dimmed, red-hatched (mother, debris: left out)
// Until the mask for the current threshold is ready, voxels above the threshold are plain grey.

uniform sampler3D u_volume;     // GL_R8 intensities 0..255
uniform sampler3D u_mask;       // GL_R8, value 1 (= 1/255 normalised) where the voxel will print
uniform mat4 u_frag_to_tex;     // gl_FragCoord.xy (framebuffer pixels) -> 3-D texture coordinate
uniform float u_threshold;      // 0..255
uniform bool u_show_mask;
uniform ivec2 u_plane_axes;     // texture axes running across (u) and down/up (v) the view
uniform vec2 u_cursor;          // the cursor's texture coordinate along u and v
uniform vec3 u_line_u_colour;   // the line at constant u marks the view whose slices are normal to u
uniform vec3 u_line_v_colour;
uniform float u_pixel_ratio;    // device pixels per logical pixel

out vec4 frag_colour;

const vec3 kBackground = vec3(0.085, 0.09, 0.10);
const vec3 kFluid = vec3(0.16, 0.42, 1.0);
const vec3 kPrint = vec3(1.0, 0.62, 0.22);
const vec3 kDiscard = vec3(0.90, 0.16, 0.14);
const vec3 kOutsideScan = vec3(0.0);  // the voxel's own (zero) grey, untinted
const float kGapPx = 9.0;       // the crosshair leaves the voxel under the cursor visible

vec3 voxelColour(vec3 tex)
{
    float value = texture(u_volume, tex).r;
    vec3 grey = vec3(value);
    if (value == 0.0)  // GL_R8 with nearest filtering: exactly 0 only for a stored 0
        return kOutsideScan;
    if (value * 255.0 < u_threshold - 0.5)
        return mix(grey, kFluid, 0.55);
    if (!u_show_mask)
        return grey;
    if (texture(u_mask, tex).r > 0.5 / 255.0)
        return mix(grey, kPrint * (0.35 + 0.9 * value), 0.6);
    float stripe = mod(floor((gl_FragCoord.x + gl_FragCoord.y) / (3.0 * u_pixel_ratio)), 2.0);
    return stripe > 0.5 ? mix(grey * 0.5, kDiscard, 0.55) : grey * 0.45;
}

void main()
{
    vec3 tex = (u_frag_to_tex * vec4(gl_FragCoord.xy, 0.0, 1.0)).xyz;
    bool inside = all(greaterThanEqual(tex, vec3(0.0))) && all(lessThanEqual(tex, vec3(1.0)));
    vec3 colour = inside ? voxelColour(tex) : kBackground;

    vec2 uv = vec2(tex[u_plane_axes.x], tex[u_plane_axes.y]);
    vec2 px = max(fwidth(uv), vec2(1e-9));           // texture units per framebuffer pixel
    vec2 off = abs(uv - u_cursor) / px;              // framebuffer pixels from the crosshair lines
    float half_width = 0.6 * u_pixel_ratio;
    float gap = kGapPx * u_pixel_ratio;
    if (off.x < half_width && off.y > gap) colour = mix(colour, u_line_u_colour, 0.85);
    if (off.y < half_width && off.x > gap) colour = mix(colour, u_line_v_colour, 0.85);
    frag_colour = vec4(colour, 1.0);
}
