// The renderer's GLSL (shaders.h). Sources of the models:
//  - Skin: wrapped diffuse with a reddened band past the terminator (light scattered under the
//    skin and out again nearby), a faint broad specular, varying over the face; lips a tighter,
//    moister highlight. Per vertex: per-pixel lighting cost llvmpipe a fifth of each frame.
//  - Portrait light: a warm key above and to one side, a cool fill about a third as strong from
//    the other, a rim from behind, and sky light from above (the three-point lighting of
//    portrait photography); the key's shadows from a depth map drawn from it each frame
//    (Williams 1978, "Casting curved shadows on curved surfaces"), softened by filtering
//    several comparisons (percentage-closer filtering, Reeves, Salesin & Cook 1987).
//  - Eyes: the iris a disc of the eyeball's front of the measured diameter (assets/face.yaml),
//    with radial fibres, a lighter collarette, a darker limbal ring and the pupil; the sclera
//    off-white, pinker toward the corners; the cornea's highlight a tight specular lobe of the
//    key (the catchlight). Per pixel, since an eye is small on the screen.
//  - Hair: Kajiya & Kay (1989), the strand as a thin cylinder lit along its tangent: diffuse
//    sin(T, L), specular cos(θ_L − θ_V)^p; with two lobes shifted along the strand, a white one
//    toward the root and a tinted one toward the tip, as Marschner et al. (2003) measured real
//    fibres to reflect (R and TRT) and Scheuermann (2004) made practical; darker toward the root,
//    where a lock shadows itself.
#include "render/shaders.h"

namespace kouxing::render::shaders {

// (the lights' directions and colours come before it, from render/materials.h)
const char* const kLighting = R"(
// The skin's and the hair's fine detail: value noise in two fields (render/skin_paint.h
// detailNoise), whose lattices are a texture: R, G field 0 at a cell of a layer and of the next
// layer, B, A field 1. One filtered fetch mixes a cell's corners as value noise does: the point is
// moved within its cell by the smoothstep, and the texture's linear filter weighs the corners by
// what is left; then the two layers are mixed (a hash per corner cost llvmpipe 1.5 times as much).
uniform sampler2D detailPlane;
vec2 detailNoise(vec3 p) {
  vec3 cell = floor(p), f = p - cell, s = f * f * (3.0 - 2.0 * f);
  vec2 uv = cell.xy + vec2(37.0, 17.0) * cell.z + s.xy;
  vec4 layers = textureLod(detailPlane, (uv + 0.5) / 256.0, 0.0);
  return mix(layers.xz, layers.yw, s.z);
}

uniform sampler2DShadow shadowMap;
uniform mat4 lightViewProjection;
uniform float shadowTexel;  // one texel of the shadow map, in its 0 … 1 coordinates
uniform float shadows;      // 1: the key casts shadows; 0: none (the fast look)

// How much of the key light reaches p (0 … 1) from `taps` filtered comparisons (each of a 2×2
// block): one, or four `spread` texels apart. DETAILED (0 or 1) is defined before it: llvmpipe
// would run both sides of a branch on a uniform, so the fast look is its own program, without
// shadows.
float keyLightFrom(vec3 p, vec3 n, float spread, int taps) {
#if !DETAILED
  return 1.0;
#endif
  if (shadows < 0.5) return 1.0;
  vec4 q = lightViewProjection * vec4(p + n * 0.0006, 1.0);
  vec3 c = q.xyz / q.w * 0.5 + 0.5;
  if (taps == 1) return texture(shadowMap, vec3(c.xy, c.z - 0.0008));
  vec2 d = vec2(0.5 * spread * shadowTexel);
  return 0.25 * (texture(shadowMap, vec3(c.xy + d, c.z - 0.0008)) + texture(shadowMap, vec3(c.xy - d, c.z - 0.0008)) +
                 texture(shadowMap, vec3(c.xy + vec2(d.x, -d.y), c.z - 0.0008)) +
                 texture(shadowMap, vec3(c.xy + vec2(-d.x, d.y), c.z - 0.0008)));
}
float keyLight(vec3 p, vec3 n, float spread) { return keyLightFrom(p, n, spread, 4); }
// per vertex, where the skin's triangles between the vertices soften it anyway
float keyLightOnce(vec3 p, vec3 n) { return keyLightFrom(p, n, 0.0, 1); }

// A surface lit by the four lights; `key` is keyLight's.
vec3 lightSurface(vec3 albedo, vec3 n, vec3 v, float wrap, float shininess, float specularStrength, vec3 scatter,
                  float key, out vec3 highlight) {
  float nl = dot(n, keyDirection);
  float diffuse = max(0.0, (nl + wrap) / (1.0 + wrap));
  vec3 h = normalize(keyDirection + v);
  float specular = specularStrength * pow(max(0.0, dot(n, h)), shininess) * step(0.0, nl);
  highlight = keyColour * vec3(specular) * key;
  vec3 lit = keyColour * (albedo * diffuse + scatter * (2.0 * (diffuse - max(0.0, nl)))) * mix(0.12, 1.0, key);
  lit += highlight;
  lit += fillColour * albedo * max(0.0, (dot(n, fillDirection) + wrap) / (1.0 + wrap));
  lit += rimColour * albedo * max(0.0, (dot(n, rimDirection) + wrap) / (1.0 + wrap));
  lit += albedo * mix(groundColour, skyColour, n.y * 0.5 + 0.5);
  return lit;
}

// Hair lit along its tangent t (Kajiya–Kay) with two lobes shifted along the strand, a white
// one (`shine` of the key) and one of the hair's colour; n the skin's normal under it, `key`
// keyLight's. (render/materials.cpp lightHair is the same for the strands, lit on the CPU.)
vec3 lightHair(vec3 albedo, vec3 t, vec3 n, vec3 v, float key, float shine) {
  float tl = dot(t, keyDirection);
  float facing = max(0.0, 0.7 * dot(n, keyDirection) + 0.55);
  float diffuse = sqrt(max(0.0, 1.0 - tl * tl)) * facing;
  vec3 h = normalize(keyDirection + v);
  vec3 t1 = normalize(t + 0.12 * n), t2 = normalize(t - 0.10 * n);
  float th1 = dot(t1, h), th2 = dot(t2, h);
  float primary = pow(max(0.0, 1.0 - th1 * th1), 57.5);
  float secondary = pow(max(0.0, 1.0 - th2 * th2), 15.0);
  vec3 shade = keyColour * mix(0.22, 1.0, key) * (albedo * diffuse + (shine * primary + 1.5 * albedo * secondary) * facing);
  shade += fillColour * albedo * 0.6 * max(0.0, dot(n, fillDirection) + 0.4);
  shade += rimColour * albedo * 1.3 * max(0.0, dot(n, rimDirection) + 0.2);
  shade += albedo * mix(groundColour, skyColour, n.y * 0.5 + 0.5);
  return shade;
}
)";

const char* const kSurfaceVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float occlusion;
layout(location = 3) in vec4 paint;    // skin: vermilion, lip line, painted brow, lash line
layout(location = 4) in vec3 tint;
layout(location = 5) in vec4 paint2;   // skin: lid margin, hair over the scalp, the sheen's share, the fine detail's
layout(location = 6) in vec3 rest;     // skin: the vertex at rest (the skin's fine detail stays on it)
uniform mat4 viewProjection;
uniform vec3 cameraPosition;
const int material = MATERIAL;  // 0 skin, 2 teeth, 3 gums, 4 tongue, 5 cloth: a program each
uniform float mouthLight;    // how much light gets into the mouth: 1 wide open … less when nearly shut
uniform vec3 skinAlbedo, hairAlbedo, clothAlbedo;
const float detailed = float(DETAILED);  // 1: the skin's fine detail per pixel (the full look)
out vec3 encodedShade;
out vec3 restPosition;
out float skinDetail;        // how much of the skin's fine detail shows here (0 … 1)

void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  restPosition = rest;
  vec3 n = normalize(normal);
  vec3 v = normalize(cameraPosition - position);
  if (dot(n, v) < 0.0) n = -n;  // thin parts (the eyelids' rims) are seen from behind
  vec3 albedo = skinAlbedo * tint;
  float wrap = 0.5, shininess = 14.0, specularStrength = 0.045;
  vec3 scatter = vec3(0.26, 0.06, 0.03);
  float inside = occlusion;
  if (material == 0) {
    float lip = paint.x;
    albedo = mix(albedo, kLipAlbedo * (skinAlbedo / kSkinAlbedo), lip * 0.85);
    albedo *= 1.0 - kLipLineDarkening * paint.y;  // where the lips meet
    shininess = mix(shininess, 55.0, lip);
    specularStrength = mix(specularStrength, 0.22, lip) * (0.6 + 0.9 * paint2.z);
    albedo = mix(albedo, kBrowAlbedo, paint.z * 0.92);  // brows (painted: the fast look's)
    albedo = mix(albedo, kLashAlbedo, paint.w * 0.9);   // lash line
    // the lid margin: moist and pinker, with a tear line's glint
    albedo = mix(albedo, vec3(0.62, 0.34, 0.32) * (skinAlbedo / kSkinAlbedo), paint2.x * 0.6);
    shininess = mix(shininess, 70.0, paint2.x);
    specularStrength = mix(specularStrength, 0.5, paint2.x);
    // where hair grows, its colour shows between the strands
    albedo = mix(albedo, hairAlbedo, paint2.y * 0.9);
    specularStrength *= 1.0 - 0.8 * max(max(paint.z, paint.w), paint2.y);
  }
  if (material == 2) {
    // enamel: white and glossy over the dentine, translucent toward the biting edge (paint.x),
    // where less light comes back and what does is cooler; a wet highlight, stronger at grazing angles
    float edge = paint.x;
    albedo = mix(kTeethAlbedo, kEnamelEdgeAlbedo, edge);
    wrap = 0.35; shininess = 80.0; specularStrength = 0.45 + 0.6 * pow(1.0 - max(0.0, dot(n, v)), 4.0);
    scatter = mix(vec3(0.06, 0.045, 0.03), vec3(0.01, 0.015, 0.03), edge);
  }
  if (material == 3) {
    // gums: pink mucosa under a film of saliva, so a sharper, brighter highlight than the skin's
    albedo = kGumsAlbedo; wrap = 0.4; shininess = 70.0; specularStrength = 0.35 + 0.4 * pow(1.0 - max(0.0, dot(n, v)), 3.0);
    scatter = vec3(0.15, 0.02, 0.02);
  }
  if (material == 4) { albedo = kTongueAlbedo; wrap = 0.5; shininess = 40.0; specularStrength = 0.2; scatter = vec3(0.18, 0.03, 0.03); }
  if (material == 5) {
    // cotton: matte, a little sheen at grazing angles (its fibres), no light under its surface
    albedo = clothAlbedo * tint; wrap = 0.3; shininess = 6.0; specularStrength = 0.02; scatter = vec3(0.0);
    albedo += clothAlbedo * 0.35 * pow(1.0 - max(0.0, dot(n, v)), 3.0);
  }
  if (material >= 2 && material <= 4) inside = 1.0 - (1.0 - inside) * mouthLight;  // teeth, gums, tongue: all inside
  else if (material == 0) inside = 1.0 - (1.0 - inside) * mix(1.0, mouthLight, step(0.01, inside));
  float key = material >= 2 && material <= 4 ? 1.0 : keyLightOnce(position, n);
  // fine detail on the skin (none on the lips, the lid margins, under hair or in the mouth: render/skin_paint.h fineDetailShown)
  skinDetail = material == 0 ? detailed * paint2.w : 0.0;
  vec3 highlight;
  vec3 shade = lightSurface(albedo, n, v, wrap, shininess, specularStrength, scatter, key, highlight);
  shade *= mix(1.0, kDeepestMouth, inside);  // the mouth darkens with depth
  encodedShade = pow(shade, vec3(1.0 / 2.2));
}
)";

// Gamma-encoded in the vertex shader. The skin's fine detail per pixel, on its rest position so
// that it stays on the skin: mottling of its colour at 1–4 mm (what pigment and blood vessels
// under it make) and a relief of pores and fine lines at 0.5 mm, lit as a bump by the key's
// direction on the screen (the detail's slope across the pixels, toward the light, brightens).
const char* const kSurfaceFragment = R"(
in vec3 encodedShade;
in vec3 restPosition;
in float skinDetail;
uniform vec2 keyOnScreen;  // the key light's direction in the picture
out vec4 colour;
void main() {
  vec3 shade = encodedShade;
#if DETAILED && SKIN_DETAIL
  // each scale only where a pixel is smaller than it (finer, it would only alias: its mean); the
  // finer two only in the program for close pictures (FINE_DETAIL); none in the programs of the
  // other materials (SKIN_DETAIL 0), which show none
  float mottle = (detailNoise(restPosition / 0.0025 + 7.1).x - 0.5) * 0.05 +
                 (detailNoise(restPosition / 0.006 + 2.7).y - 0.5) * 0.03;
#if FINE_DETAIL
  float pixel = length(fwidth(restPosition));
  float fine = 1.0 - smoothstep(0.25, 0.6, pixel / 0.0013), finest = 1.0 - smoothstep(0.25, 0.6, pixel / 0.0005);
  mottle += (detailNoise(restPosition / 0.0013).y - 0.5) * 0.08 * fine;
  float relief = detailNoise(restPosition / 0.0005 + 3.3).x;
  // the slope of the relief across the picture, toward the light: a bump's shading
  float lit = dot(vec2(dFdx(relief), dFdy(relief)), keyOnScreen);
  mottle += finest * (clamp(0.4 * lit, -0.05, 0.05) - 0.04 * (relief - 0.5));
#endif
  shade *= 1.0 + skinDetail * mottle;
#endif
  colour = vec4(shade, 1.0);
}
)";

const char* const kEyeVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 4) in vec3 direction;  // from the eyeball's centre, at rest, in the head's frame
uniform mat4 viewProjection;
out vec3 worldPosition, worldNormal, restDirection;
void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  worldPosition = position;
  worldNormal = normal;
  restDirection = direction;
}
)";

const char* const kEyeFragment = R"(
in vec3 worldPosition, worldNormal, restDirection;
uniform vec3 cameraPosition;
uniform vec3 irisAlbedo, irisRingAlbedo;
uniform float irisSine, pupilSine;  // the iris's and the pupil's edges: sin of their angle from the eye's axis
out vec4 colour;

void main() {
  vec3 n = normalize(worldNormal);
  vec3 v = normalize(cameraPosition - worldPosition);
  vec3 d = normalize(restDirection);
  float r = d.z > 0.0 ? length(d.xy) / irisSine : 4.0;  // 0 at the axis, 1 at the limbus
  vec3 albedo;
  float gloss = 1.0;
  if (r < 1.0) {
    float p = pupilSine / irisSine;
    float angle = atan(d.y, d.x);
#if DETAILED
    // fibres running out from the pupil, a collarette a third of the way out, crypts, the ring
#if COARSE  // (the finer fibres, 70 round the iris, are under a pixel: their mean)
    float fibres = detailNoise(vec3(angle * 28.0, r * 3.0, 0.5)).x * 0.6 + 0.2;
#else
    float fibres = detailNoise(vec3(angle * 28.0, r * 3.0, 0.5)).x * 0.6 + detailNoise(vec3(angle * 70.0, r * 9.0, 3.5)).y * 0.4;
#endif
    float collarette = exp(-pow((r - p - 0.16) / 0.06, 2.0));
    albedo = irisAlbedo * (0.65 + 0.7 * fibres + 0.35 * collarette);
#else
    albedo = irisAlbedo;
#endif
    albedo = mix(albedo, irisRingAlbedo, smoothstep(0.80, 0.98, r));
    albedo = mix(kPupilAlbedo, albedo, smoothstep(p - 0.02, p + 0.02, r));
  } else {
    // the white: warm off-white, pinker and darker toward the corners
    float corner = smoothstep(1.3, 2.6, r);
    albedo = mix(kEyeWhiteAlbedo, vec3(0.78, 0.62, 0.58), corner * 0.6) * (1.0 - 0.12 * corner);
    albedo = mix(irisRingAlbedo, albedo, smoothstep(1.0, 1.08, r));  // the limbus fades into the white
  }
  float key = keyLight(worldPosition, n, 1.5);
  // light under the upper lid is shared: the eye is in the lid's and the socket's shade
  float lidShade = mix(0.55, 1.0, key);
  float nl = dot(n, keyDirection);
  float diffuse = max(0.0, (nl + 0.2) / 1.2);
  vec3 shade = albedo * (keyColour * diffuse * mix(0.15, 1.0, key) + fillColour * max(0.0, dot(n, fillDirection) + 0.2) +
                         mix(groundColour, skyColour, n.y * 0.5 + 0.5) * lidShade);
  // the cornea's catchlight: a small, bright reflection of the key (and a faint one of the fill)
  vec3 h = normalize(keyDirection + v);
  shade += keyColour * (1.6 * pow(max(0.0, dot(n, h)), 900.0) + 0.12 * pow(max(0.0, dot(n, h)), 60.0)) * key * gloss;
  vec3 hf = normalize(fillDirection + v);
  shade += fillColour * 0.8 * pow(max(0.0, dot(n, hf)), 600.0);
  colour = vec4(pow(shade, vec3(1.0 / 2.2)), 1.0);
}
)";

const char* const kStrandVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 tangent;   // along the strand, toward its tip
layout(location = 2) in vec4 strand;    // side (−1, 1), width (m), along (0 root … 1 tip), shade
layout(location = 3) in vec4 lit;       // its colour as lit (gamma-encoded, render/materials.h lightHair); w 1 for a lock
uniform mat4 viewProjection;
uniform vec3 cameraPosition;
uniform float pixelAngle;  // one pixel at a distance of one metre
uniform float standsFor;   // how many hairs each drawn one stands for (lines: level_of_detail.h)
const float lines = float(LINES);  // 1: drawn as lines (a pixel wide, as the fine hairs are), not ribbons
out vec3 encodedShade;
out float coverage;
out vec3 ribbon;  // across (−1 … 1), along (0 … 1), the strand's own number (0 … 1)

void main() {
  vec3 t = normalize(tangent);
  vec3 toEye = cameraPosition - position;
  float distance = length(toEye);
  vec3 across = cross(t, toEye / distance);
  across = length(across) > 1e-5 ? normalize(across) : vec3(1, 0, 0);
  float pixel = pixelAngle * distance;
  float drawn = max(strand.y, pixel);  // at least a pixel wide, fainter instead of thinner
  // a hair thinner than a pixel is never alone in it (lashes and brow hairs grow in clumps that
  // cross within a pixel): its share of the pixel raised to the root
  coverage = sqrt(clamp(strand.y / drawn, 0.0, 1.0));
  // standing for n hairs in one place: what n of them cover of a pixel together
  if (lines > 0.5) coverage = 1.0 - pow(1.0 - coverage, standsFor);
  gl_Position = viewProjection * vec4(position + across * ((1.0 - lines) * 0.5 * drawn * strand.x), 1.0);
  ribbon = vec3(strand.x, strand.z, fract(strand.w * 7.31));
  encodedShade = lit.rgb;
}
)";

// A lock of scalp hair is drawn as the five strands it holds, side by side across it, each of its own
// width, brightness and length (where they are finer than a pixel, their mean); brows and lashes
// are single hairs.
const char* const kStrandFragment = R"(
in vec3 encodedShade;
in float coverage;
in vec3 ribbon;
out vec4 colour;
float hash(float x) { return fract(sin(x * 12.9898) * 43758.5453); }
void main() {
  float alpha = coverage;
  vec3 shade = encodedShade;
#if !LINES
  {  // (every lock is a ribbon; the lines are brow hairs and lashes)
    const float strands = 5.0;
    float x = (ribbon.x * 0.5 + 0.5) * strands;
    float i = floor(x), f = fract(x);
    float h = hash(i + ribbon.z * 97.0);
    float width = 0.35 + 0.4 * h;
    float one = 1.0 - smoothstep(0.5 * width, 0.5 * width + 0.2, abs(f - 0.5));
    one = mix(one, 0.6, clamp(2.0 * fwidth(x) - 0.6, 0.0, 1.0));
    float end = 0.7 + 0.3 * h;
    alpha *= one * (1.0 - smoothstep(end - 0.1, end, ribbon.y)) * (1.0 - smoothstep(0.75, 1.0, abs(ribbon.x)));
    shade *= 0.8 + 0.4 * h;
  }
#endif
  colour = vec4(shade, alpha);
}
)";

const char* const kHairLayerVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 flow;       // the hair's way, posed
layout(location = 3) in vec3 rest;       // the rest position: the strands' pattern stays on the head
layout(location = 4) in vec4 restFlow;   // xyz the hair's way at rest; w how dense it is (0 … 1)
uniform mat4 viewProjection;
out vec3 worldPosition, worldNormal, worldFlow, restPosition, restWay;
out float cover;
void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  worldPosition = position;
  worldNormal = normal;
  worldFlow = flow;
  restPosition = rest;
  restWay = restFlow.xyz;
  cover = restFlow.w;
}
)";

const char* const kHairLayerFragment = R"(
in vec3 worldPosition, worldNormal, worldFlow, restPosition, restWay;
in float cover;
uniform vec3 cameraPosition;
uniform vec3 hairAlbedo;
out vec4 colour;

// noise drawn out along the hair's way: streaks, `across` metres wide, ten times as long
float streaks(vec3 p, vec3 way, float across) {
  vec3 q = p - 0.9 * dot(p, way) * way;
  return detailNoise(q / across).x;
}

void main() {
  vec3 n = normalize(worldNormal);
  vec3 v = normalize(cameraPosition - worldPosition);
  vec3 t = worldFlow - dot(worldFlow, n) * n;
  t = length(t) > 1e-6 ? normalize(t) : vec3(0, -1, 0);
  vec3 way = normalize(restWay);
  // locks of a few millimetres and the strands in them (their mean where finer than a pixel)
  float lock = streaks(restPosition, way, 0.0022);
#if COARSE  // pictures of large pixels (level_of_detail.h): the strands' mean, one shadow comparison
  float body = 0.55 + 0.45 * lock;
  float key = keyLightOnce(worldPosition, n);
#else
  float strand = streaks(restPosition + 0.37, way, 0.00045);
  float fine = clamp(1.6 - 1.0e3 * length(fwidth(restPosition)), 0.0, 1.0);
  float body = 0.55 + 0.45 * lock + (strand - 0.5) * 0.5 * fine;
  float key = keyLight(worldPosition, n, 1.5);
#endif
  vec3 albedo = hairAlbedo * (0.55 + 0.9 * body);
  // Kajiya–Kay, per pixel
  vec3 shade = lightHair(albedo, t, n, v, key, 0.05 * (0.5 + lock));
  // at the hairline the layer breaks into wisps along the strands
  float alpha = smoothstep(0.0, 1.0, (cover - 0.15 * (1.0 - lock)) * 1.6);
  colour = vec4(pow(shade, vec3(1.0 / 2.2)), alpha);
}
)";

const char* const kDepthVertex = R"(
layout(location = 0) in vec3 position;
uniform mat4 viewProjection;
void main() { gl_Position = viewProjection * vec4(position, 1.0); }
)";

const char* const kDepthFragment = R"(
void main() {}
)";

const char* const kBackdropVertex = R"(
out vec2 at;
void main() {
  vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  at = corner;
  gl_Position = vec4(corner, 0.999, 1.0);
}
)";

const char* const kBackdropFragment = R"(
in vec2 at;
uniform vec3 backdropCentre, backdropEdge;
uniform float aspect;
out vec4 colour;
void main() {
  // a studio backdrop: lighter behind the head, a little above the middle, darker to the corners
  vec2 p = vec2(at.x * aspect, at.y - 0.25);
  float fall = smoothstep(0.0, 1.6, length(p));
  colour = vec4(mix(backdropCentre, backdropEdge, fall), 1.0);
}
)";

}  // namespace kouxing::render::shaders
