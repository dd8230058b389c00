"""GLSL 330 core sources for every pass the renderer draws.

Lighting is done per vertex where it can be (llvmpipe shades pixels on the CPU, on its worker
threads): two key lights from the floodlight towers, a sky/ground hemisphere term and an ambient
floor. llvmpipe also sets up every primitive on the thread that submits it, so passes with many
small primitives are kept few. Shadows fall on the grass from two towers' lamps, computed per
pixel against each capsule (SHADOW_VERT).
"""

from game.render import meshes
from game.render.skinning import MAX_BONES

LIGHTING = """
uniform vec3 u_key0;  // unit vectors toward the two floodlight towers that cast shadows
uniform vec3 u_key1;
vec3 floodlit(vec3 n, vec3 base) {
    float k = 0.55 * max(dot(n, u_key0), 0.0) + 0.45 * max(dot(n, u_key1), 0.0);
    float hemi = 0.5 + 0.5 * n.y;
    return base * (0.22 + 0.30 * hemi + 0.75 * k);
}
"""

STATIC_VERT = """
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in float a_lit;
uniform mat4 u_vp;
out vec3 v_colour;
""" + LIGHTING + """
void main() {
    vec3 n = normalize(a_normal);
    v_colour = a_lit > 0.5 ? floodlit(n, a_colour) : a_colour;
    gl_Position = u_vp * vec4(a_position, 1.0);
}
"""

COLOUR_FRAG = """
#version 330 core
in vec3 v_colour;
out vec4 frag;
void main() { frag = vec4(v_colour, 1.0); }
"""

# One capsule a row of the instance buffer (game.render.passes.bodies): its ends, radius
# and colour, read by the bodies' and the shadows' vertex shaders alike.
CAPSULE_ROWS = """
layout(location = 2) in vec3 i_a;
layout(location = 3) in vec3 i_b;
layout(location = 4) in float i_radius;
layout(location = 5) in vec3 i_colour;
"""

# Bodies are capsules traced per pixel: each is drawn as the box round it (12 triangles, the
# near half culled), and each pixel of the box asks where the ray from the eye meets the
# capsule, if it does, writing that point's depth and lighting it by its true normal. A mesh
# smooth enough for the kicker close up was 140 triangles a capsule, each set up by llvmpipe
# on the submitting thread; pixels are shaded on its worker threads.
CAPSULE_VERT = """
#version 330 core
layout(location = 0) in vec3 a_corner;   // a corner of the unit cube, -1 .. 1
""" + CAPSULE_ROWS + """uniform mat4 u_vp;
out vec3 v_world;
flat out vec3 v_a;
flat out vec3 v_b;
flat out float v_radius;
flat out vec3 v_colour;
void main() {
    vec3 axis = i_b - i_a;
    float len = length(axis);
    vec3 y = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
    vec3 helper = abs(y.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 x = normalize(cross(helper, y));
    vec3 z = cross(x, y);
    float r = i_radius * 1.02;  // a little room, so the edge pixels are inside the box
    v_world = 0.5 * (i_a + i_b) + a_corner.x * r * x + a_corner.y * (0.5 * len + r) * y
              + a_corner.z * r * z;
    v_a = i_a;
    v_b = i_b;
    v_radius = i_radius;
    v_colour = i_colour;
    gl_Position = u_vp * vec4(v_world, 1.0);
}
"""

# Skinned bodies (game.render.skinning): a low-poly mesh a person, every vertex carried by up
# to two bones whose matrices (bone -> world) come from the posed capsules each frame; all the
# bodies of a frame share one uniform array and one draw. Lit per vertex, like the stadium.
SKIN_VERT = """
#version 330 core
layout(location = 0) in vec3 a_position;  // in its bone's units
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in vec2 a_joints;
layout(location = 4) in float a_weight;   // of the first joint; the second takes the rest
uniform mat4 u_vp;
uniform mat4 u_bones[""" + str(MAX_BONES) + """];
out vec3 v_colour;
""" + LIGHTING + """
void main() {
    mat4 m = u_bones[int(a_joints.x)] * a_weight + u_bones[int(a_joints.y)] * (1.0 - a_weight);
    vec3 n = normalize(mat3(m) * a_normal);  // bones scale uniformly: no inverse needed
    v_colour = floodlit(n, a_colour) + 0.08 * pow(max(n.y, 0.0), 4.0);
    gl_Position = u_vp * (m * vec4(a_position, 1.0));
}
"""

CAPSULE_FRAG = """
#version 330 core
in vec3 v_world;
flat in vec3 v_a;
flat in vec3 v_b;
flat in float v_radius;
flat in vec3 v_colour;
uniform mat4 u_vp;
uniform vec3 u_eye;
out vec4 frag;
""" + LIGHTING + """
// the nearest t > 0 where ro + t rd (rd of unit length) meets a ball of radius r round c
float ball_hit(vec3 ro, vec3 rd, vec3 c, float r) {
    vec3 oc = ro - c;
    float b = dot(oc, rd);
    float h = b * b - (dot(oc, oc) - r * r);
    return h < 0.0 ? -1.0 : -b - sqrt(h);
}
// the same for the capsule a-b of radius r: its side (a cylinder between the ends) or a cap
float capsule_hit(vec3 ro, vec3 rd, vec3 a, vec3 b, float r) {
    vec3 ba = b - a;
    float ll = dot(ba, ba);
    if (ll < 1e-10) return ball_hit(ro, rd, a, r);
    vec3 oa = ro - a;
    float bard = dot(ba, rd);
    float baoa = dot(ba, oa);
    float k2 = ll - bard * bard;
    float k1 = ll * dot(oa, rd) - baoa * bard;
    float k0 = ll * dot(oa, oa) - baoa * baoa - r * r * ll;
    float h = k1 * k1 - k2 * k0;
    if (h < 0.0) return -1.0;  // misses even the endless cylinder round the axis
    float t = k2 > 1e-10 ? (-k1 - sqrt(h)) / k2 : 0.0;  // (along the axis: no side to hit)
    float along = baoa + t * bard;  // where on the axis, times its length
    if (k2 > 1e-10 && along > 0.0 && along < ll) return t;
    return ball_hit(ro, rd, along <= 0.0 ? a : b, r);  // past an end: that end's cap
}
void main() {
    vec3 rd = normalize(v_world - u_eye);
    float t = capsule_hit(u_eye, rd, v_a, v_b, v_radius);
    if (t <= 0.0) discard;
    vec3 p = u_eye + rd * t;
    vec3 ba = v_b - v_a;
    float s = clamp(dot(p - v_a, ba) / max(dot(ba, ba), 1e-10), 0.0, 1.0);
    vec3 n = normalize(p - (v_a + s * ba));
    vec4 clip = u_vp * vec4(p, 1.0);
    gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
    frag = vec4(floodlit(n, v_colour) + 0.08 * pow(max(n.y, 0.0), 4.0), 1.0);
}
"""

# A capsule's shadow on the grass from one lamp, worked out per pixel: a quad on the ground
# round where the capsule's ends fall along the lamp's rays, and for each of its pixels the
# question "does the ray from here to the lamp pass within the radius of the capsule's axis?"
# Two triangles a capsule instead of a flattened mesh of dozens: llvmpipe sets up every
# triangle on the submitting thread, while pixels are shaded on its worker threads.
GROUND_SHADOW = "0.016"  # metres above the grass, so the shadow never fights it for depth

SHADOW_VERT = """
#version 330 core
layout(location = 0) in vec2 a_corner;   // -1 .. 1 along the shadow, then across it
""" + CAPSULE_ROWS + """uniform mat4 u_vp;
uniform vec3 u_lamp;
out vec3 v_ground;
flat out vec3 v_a;
flat out vec3 v_b;
flat out float v_radius;
const float GROUND = """ + GROUND_SHADOW + """;
vec2 onto_ground(vec3 p, out float reach) {
    // where the lamp's ray through p meets the ground, and how far the shadow of a ball of
    // i_radius there can reach (longer the lower the lamp stands over it)
    float h = max(u_lamp.y - p.y, 0.05);
    float t = (u_lamp.y - GROUND) / h;
    reach = i_radius * t * length(u_lamp - p) / h;
    return (u_lamp + (p - u_lamp) * t).xz;
}
void main() {
    float ra, rb;
    vec2 pa = onto_ground(i_a, ra);
    vec2 pb = onto_ground(i_b, rb);
    vec2 d = pb - pa;
    float len = length(d);
    vec2 along = len > 1e-5 ? d / len : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    float reach = max(ra, rb) * 1.05 + 0.02;
    vec2 xz = 0.5 * (pa + pb) + along * a_corner.x * (0.5 * len + reach)
              + across * a_corner.y * reach;
    v_ground = vec3(xz.x, GROUND, xz.y);
    v_a = i_a;
    v_b = i_b;
    v_radius = i_radius;
    gl_Position = u_vp * vec4(v_ground, 1.0);
}
"""

SHADOW_FRAG = """
#version 330 core
in vec3 v_ground;
flat in vec3 v_a;
flat in vec3 v_b;
flat in float v_radius;
uniform vec3 u_lamp;
uniform float u_shadow_alpha;
out vec4 frag;
// the least distance between segments p0-p1 and a-b (clamped closest points; p0 != p1)
float segments_apart(vec3 p0, vec3 p1, vec3 a, vec3 b) {
    vec3 d1 = p1 - p0;
    vec3 d2 = b - a;
    vec3 r = p0 - a;
    float l1 = dot(d1, d1);
    float l2 = dot(d2, d2);
    float c = dot(d1, r);
    float s;
    float t = 0.0;
    if (l2 < 1e-8) {  // a ball: the axis is a point
        s = clamp(-c / l1, 0.0, 1.0);
    } else {
        float f = dot(d2, r);
        float k = dot(d1, d2);
        float den = l1 * l2 - k * k;
        s = den > 1e-8 ? clamp((k * f - c * l2) / den, 0.0, 1.0) : 0.0;
        t = (k * s + f) / l2;
        if (t < 0.0) {
            t = 0.0;
            s = clamp(-c / l1, 0.0, 1.0);
        } else if (t > 1.0) {
            t = 1.0;
            s = clamp((k - c) / l1, 0.0, 1.0);
        }
    }
    return length(p0 + d1 * s - (a + d2 * t));
}
void main() {
    // a hard edge: a softened one would leave its stencil mark on pixels it only half
    // darkened, and an overlapping capsule could not finish them (light seams)
    if (segments_apart(v_ground, u_lamp, v_a, v_b) > v_radius) discard;
    frag = vec4(0.0, 0.0, 0.0, u_shadow_alpha);
}
"""

BALL_VERT = """
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_vp;
uniform mat4 u_model;   // position, orientation (3x3 from the frame) and radius
out vec2 v_uv;
out float v_light;
""" + LIGHTING + """
void main() {
    vec3 n = normalize(mat3(u_model) * a_normal);
    v_light = floodlit(n, vec3(1.0)).r + 0.25 * pow(max(dot(n, u_key0), 0.0), 8.0);
    v_uv = a_uv;
    gl_Position = u_vp * u_model * vec4(a_position, 1.0);
}
"""

BALL_FRAG = """
#version 330 core
in vec2 v_uv;
in float v_light;
uniform sampler2D u_texture;
out vec4 frag;
void main() { frag = vec4(texture(u_texture, v_uv).rgb * v_light, 1.0); }
"""

CLOTH_VERT = """
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_vp;
out vec3 v_world;
out vec2 v_uv;
void main() {
    v_world = a_position;
    v_uv = vec2(a_uv.x, 1.0 - a_uv.y);  // cloth uvs run v down from the image's top row
    gl_Position = u_vp * vec4(a_position, 1.0);
}
"""

CLOTH_FRAG = """
#version 330 core
in vec3 v_world;
in vec2 v_uv;
uniform vec4 u_colour;     // a tint (white for a textured flag)
uniform sampler2D u_texture;
uniform vec3 u_key0;
uniform vec3 u_key1;
out vec4 frag;
void main() {
    // the cloth's normal from screen-space derivatives: no per-frame normals on the CPU
    vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
    float k = 0.55 * abs(dot(n, u_key0)) + 0.45 * abs(dot(n, u_key1));
    frag = vec4(texture(u_texture, v_uv).rgb * u_colour.rgb * (0.35 + 0.8 * k), 1.0);
}
"""

# The net's twine: position in, one colour out, nothing interpolated. llvmpipe sets every line
# up on the submitting thread and pays for each value carried to the pixels; the net is
# thousands of lines, so it carries none.
TWINE_VERT = """
#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_vp;
void main() { gl_Position = u_vp * vec4(a_position, 1.0); }
"""

TWINE_FRAG = """
#version 330 core
uniform vec4 u_colour;
out vec4 frag;
void main() { frag = u_colour; }
"""

_FAN = {  # the figure's numbers (game.render.meshes) as GLSL literals
    "BLOCK": str(meshes.CROWD_BLOCK), "SPACING": f"{meshes.SEAT_SPACING:.6f}",
    "HALF_WIDTH": f"{meshes.FAN_HALF_WIDTH:.6f}", "SHIFT": f"{meshes.FAN_SHIFT:.6f}",
    "TORSO0": f"{meshes.FAN_TORSO[0]:.6f}", "TORSO1": f"{meshes.FAN_TORSO[1]:.6f}",
    "HEAD_HALF_WIDTH": f"{meshes.FAN_HEAD_HALF_WIDTH:.6f}",
    "HEAD0": f"{meshes.FAN_HEAD[0]:.6f}", "HEAD1": f"{meshes.FAN_HEAD[1]:.6f}",
    "SIZE0": f"{meshes.FAN_SIZE[0]:.6f}", "SIZE1": f"{meshes.FAN_SIZE[1]:.6f}",
    "JUMP": f"{meshes.FAN_JUMP:.6f}",
}


def _fan(source: str) -> str:
    for name, value in _FAN.items():
        source = source.replace(f"@{name}@", value)
    return source


# The crowd: one quad a fan, cut to his shape per pixel. As a mesh (a quad for the torso and
# one for the head) the crowd was 4 triangles a fan, some 9,000 in view, each set up by llvmpipe
# on the submitting thread; one quad a block of eight, searched per pixel for its fan, moved
# too much work onto llvmpipe's pixel threads. Each fan's look (hashed from his block and seat)
# is worked out per vertex and handed to his pixels unchanged.
CROWD_VERT = _fan("""
#version 330 core
layout(location = 0) in vec3 a_corner;    // x, y: 0 .. 1 across and up the fan; z: his seat
layout(location = 4) in vec3 i_place;     // block start x, y, z
layout(location = 5) in vec2 i_facing;    // cos and sin of the block's facing about y
layout(location = 6) in float i_block;    // the block's number (its fans keep their looks)
uniform mat4 u_vp;
uniform float u_time;
uniform float u_excite;   // 0 calm .. 1 a goal: the crowd jumps
uniform vec3 u_shirts[8];
out vec2 v_fan;           // metres in the fan's own figure: x from his middle, y up
flat out vec3 v_shirt;
flat out vec3 v_skin;
uint mix_bits(uint x) {  // a small integer hash: one spectator, one look
    x ^= x >> 16u; x *= 0x7feb352du; x ^= x >> 15u; x *= 0x846ca68bu; x ^= x >> 16u;
    return x;
}
void main() {
    uint h = mix_bits(uint(i_block) * @BLOCK@u + uint(a_corner.z));
    float h0 = float(h & 255u) / 255.0;
    float h1 = float((h >> 8u) & 255u) / 255.0;
    float h2 = float((h >> 16u) & 255u) / 255.0;
    float size = h2 < 0.07 ? 0.0 : mix(@SIZE0@, @SIZE1@, h1);  // a few empty seats: no quad
    float jump = 0.0;
    if (u_excite > 0.0) {  // jumping: a triangle wave per spectator, no sin()
        float t = fract(u_time * 1.8 + h0);
        jump = u_excite * @JUMP@ * max(1.0 - abs(t * 4.0 - 1.0), 0.0);
    }
    v_fan = vec2(mix(-@HALF_WIDTH@, @HALF_WIDTH@, a_corner.x), mix(@TORSO0@, @HEAD1@, a_corner.y));
    float x = a_corner.z * @SPACING@ + (v_fan.x + (h1 - 0.5) * 2.0 * @SHIFT@) * size;
    float y = v_fan.y * size + jump;
    float shade = clamp(1.05 - (i_place.y - 1.4) * 0.035, 0.55, 1.0);  // the back rows dimmer
    v_shirt = u_shirts[int(h0 * 7.999)] * (0.75 + 0.25 * h2) * shade;
    v_skin = mix(vec3(0.95, 0.76, 0.62), vec3(0.42, 0.28, 0.2), h1) * 0.72 * shade;
    float c = i_facing.x, s = i_facing.y;
    gl_Position = u_vp * vec4(i_place + vec3(x * c, y, -x * s), 1.0);
}
""")

CROWD_FRAG = _fan("""
#version 330 core
in vec2 v_fan;
flat in vec3 v_shirt;
flat in vec3 v_skin;
out vec4 frag;
void main() {
    float x = abs(v_fan.x), y = v_fan.y;
    if (y >= @HEAD0@) {
        if (x > @HEAD_HALF_WIDTH@) discard;
        frag = vec4(v_skin, 1.0);
        return;
    }
    float up = (y - @TORSO0@) / (@TORSO1@ - @TORSO0@);
    if (up > 1.0 || x > @HALF_WIDTH@ * mix(1.0, 0.85, up)) discard;  // the neck, the shoulders
    // the shirt: lit from the front, less so where it turns up toward the shoulders
    frag = vec4(v_shirt * (0.72 - 0.12 * up), 1.0);
}
""")

GLOW_VERT = """
#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec4 i_centre;   // x, y, z, size
layout(location = 2) in vec3 i_colour;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec2 v_corner;
out vec3 v_colour;
void main() {
    vec4 c = u_view * vec4(i_centre.xyz, 1.0);
    c.xy += a_corner * i_centre.w;
    v_corner = a_corner;
    v_colour = i_colour;
    gl_Position = u_proj * c;
}
"""

GLOW_FRAG = """
#version 330 core
in vec2 v_corner;
in vec3 v_colour;
out vec4 frag;
void main() {
    float r2 = dot(v_corner, v_corner);
    float k = max(1.0 - r2, 0.0);
    k = k * k * k;
    frag = vec4(v_colour * k, 1.0);
}
"""

SKY_VERT = """
#version 330 core
// A full-screen triangle at the far plane; its colour is worked out per vertex from the view
// ray's height (a gradient), so each pixel of sky costs no more than a flat colour.
uniform mat4 u_inv_vp;
uniform vec3 u_eye;
out vec3 v_colour;
void main() {
    int row = gl_VertexID / 2;
    vec2 p = vec2(float(gl_VertexID % 2) * 2.0 - 1.0, float(row) / 7.0 * 2.0 - 1.0);
    vec4 w = u_inv_vp * vec4(p, 1.0, 1.0);
    vec3 dir = normalize(w.xyz / w.w - u_eye);
    float t = clamp(dir.y, -0.2, 1.0);
    v_colour = mix(vec3(0.13, 0.14, 0.2), vec3(0.008, 0.012, 0.035), smoothstep(0.0, 0.45, t));
    gl_Position = vec4(p, 0.99999, 1.0);
}
"""

UI_VERT = """
#version 330 core
layout(location = 0) in vec2 a_position;  // pixels from the top-left
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform vec2 u_screen;
out vec2 v_uv;
out vec4 v_colour;
void main() {
    v_uv = a_uv;
    v_colour = a_colour;
    gl_Position = vec4(a_position.x / u_screen.x * 2.0 - 1.0,
                       1.0 - a_position.y / u_screen.y * 2.0, 0.0, 1.0);
}
"""

UI_FRAG = """
#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_texture;
out vec4 frag;
void main() { frag = v_colour * texture(u_texture, v_uv); }
"""

BACKGROUND_VERT = """
#version 330 core
void main() {  // one triangle that covers the screen
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
"""

BACKGROUND_FRAG = """
#version 330 core
// The still camera's stadium picture, colour and depth, copied pixel for pixel: later passes
// are hidden behind the stands exactly as if the stands had been drawn this frame.
uniform sampler2D u_colour;
uniform sampler2D u_depth;
out vec4 frag;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    frag = texelFetch(u_colour, p, 0);
    gl_FragDepth = texelFetch(u_depth, p, 0).r;
}
"""

BACKGROUND_RECTS_VERT = """
#version 330 core
// BACKGROUND_FRAG's copy over a few rectangles only (the parts of the screen the last frame
// drew over, game.render.regions), two triangles each
layout(location = 0) in vec2 a_position;  // a corner, in NDC
void main() {
    gl_Position = vec4(a_position, 0.0, 1.0);
}
"""
