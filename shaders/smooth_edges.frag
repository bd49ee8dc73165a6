#version 330 core
// The small background picture's edges smoothed before it is scaled up (RenderTarget): the
// sea is drawn there without multisampling, so a nearly level outline against the sky (the
// crests a low eye sees standing above the horizon) comes out as long flat runs of pixels
// joined by steps a whole pixel high, and scaled up 2.5 times they read as a staircase.
// Per pixel: where the contrast with its four neighbours is low, the pixel as it is. Else
// the edge's direction (across the larger second difference), the side of the pixel it
// lies on, and how far the edge's run reaches either way along it (until the luminance
// halfway across differs from the edge's by a quarter of its step); a pixel near the end
// of a run lies on the part of the true, sloping outline that the step cut off, and takes
// that share of its neighbour across the edge: 1/2 at the run's end, nothing at its middle.
// This is the idea of Lottes' FXAA (2009) without its sub-pixel pass.
in vec2 uv;
uniform sampler2D picture;
uniform vec2 texel;  // one pixel of it in texture coordinates
out vec4 fragColour;

const vec3 kLumaWeights = vec3(0.299, 0.587, 0.114);
// Below this step in luminance (of its brightest) a pixel is no edge's.
const float kLeastContrast = 0.04;
const float kRelativeContrast = 0.12;
// The search along an edge: its strides in pixels (they grow: a run of ~40 pixels is found).
const int kSearchSteps = 10;
const float kStride[kSearchSteps] = float[](1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 4.0, 4.0, 8.0);

float luma(vec2 at) { return dot(textureLod(picture, at, 0.0).rgb, kLumaWeights); }

void main() {
  vec4 centre = textureLod(picture, uv, 0.0);
  float m = dot(centre.rgb, kLumaWeights);
  float n = luma(uv + vec2(0.0, texel.y)), s = luma(uv - vec2(0.0, texel.y));
  float e = luma(uv + vec2(texel.x, 0.0)), w = luma(uv - vec2(texel.x, 0.0));
  float brightest = max(m, max(max(n, s), max(e, w)));
  float darkest = min(m, min(min(n, s), min(e, w)));
  if (brightest - darkest < max(kLeastContrast, kRelativeContrast * brightest)) {
    fragColour = centre;
    return;
  }
  float ne = luma(uv + texel), sw = luma(uv - texel);
  float nw = luma(uv + vec2(-texel.x, texel.y)), se = luma(uv + vec2(texel.x, -texel.y));
  // An edge running along x changes the luminance across rows (n, s), one along y across columns.
  float acrossRows = 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e) + abs(nw + sw - 2.0 * w);
  float acrossColumns = 2.0 * abs(e + w - 2.0 * m) + abs(ne + nw - 2.0 * n) + abs(se + sw - 2.0 * s);
  bool alongX = acrossRows >= acrossColumns;
  float before = alongX ? s : w, after = alongX ? n : e;
  bool afterSide = abs(after - m) >= abs(before - m);
  float step = max(abs(after - m), abs(before - m));
  vec2 across = (alongX ? vec2(0.0, texel.y) : vec2(texel.x, 0.0)) * (afterSide ? 1.0 : -1.0);
  vec2 along = alongX ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
  // Halfway across, bilinear sampling reads the mean of the two sides: the edge's luminance.
  float edge = 0.5 * (m + (afterSide ? after : before));
  vec2 start = uv + 0.5 * across;
  vec2 back = start - along, ahead = start + along;
  float backDelta = luma(back) - edge, aheadDelta = luma(ahead) - edge;
  bool backEnd = abs(backDelta) >= 0.25 * step, aheadEnd = abs(aheadDelta) >= 0.25 * step;
  for (int i = 1; i < kSearchSteps && !(backEnd && aheadEnd); ++i) {
    if (!backEnd) {
      back -= kStride[i] * along;
      backDelta = luma(back) - edge;
      backEnd = abs(backDelta) >= 0.25 * step;
    }
    if (!aheadEnd) {
      ahead += kStride[i] * along;
      aheadDelta = luma(ahead) - edge;
      aheadEnd = abs(aheadDelta) >= 0.25 * step;
    }
  }
  float toBack = alongX ? uv.x - back.x : uv.y - back.y;
  float toAhead = alongX ? ahead.x - uv.x : ahead.y - uv.y;
  bool backNearer = toBack < toAhead;
  // The run's end that is nearer: the outline steps there towards this pixel's side only if
  // the luminance beyond that end is on the far side of the edge from this pixel's.
  float endDelta = backNearer ? backDelta : aheadDelta;
  bool stepsHere = (endDelta < 0.0) != (m < edge);
  float share = stepsHere ? 0.5 - min(toBack, toAhead) / (toBack + toAhead) : 0.0;
  fragColour = textureLod(picture, uv + share * across, 0.0);
}
