uniform highp uvec4 u_seed;
uniform vec2 u_cam;        // camera x, y in the world, m
uniform vec4 u_river;      // river: y offset, phase 1, phase 2, half width (m)
uniform sampler2D u_macro;
uniform sampler2D u_detail;

// Shadows fall away from a sun in the south-south-west, 50 deg up: offset per metre of height.
const vec2 kShadow = vec2(0.287, 0.789);
const vec2 kSunDir = vec2(-0.342, -0.940);

uint Hash(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}
uint Hash2(ivec2 c, uint salt) { return Hash(uint(c.x) * 0x9e3779b1u + Hash(uint(c.y) ^ salt)); }
float U(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// Box-filtered coverage of [a, b] by a pixel of width fw centred at x.
float Band(float x, float a, float b, float fw) {
  return clamp((min(x + 0.5 * fw, b) - max(x - 0.5 * fw, a)) / fw, 0.0, 1.0);
}
float Rect(vec2 p, vec2 lo, vec2 hi, float fw) { return Band(p.x, lo.x, hi.x, fw) * Band(p.y, lo.y, hi.y, fw); }
// Coverage of stripes [kT, kT + w] for all k, box filtered (fades to w/T when fw >> T).
float StripeInt(float x, float T, float w) { float k = floor(x / T); return k * w + min(x - k * T, w); }
float Stripes(float x, float T, float w, float fw) {
  return clamp((StripeInt(x + 0.5 * fw, T, w) - StripeInt(x - 0.5 * fw, T, w)) / fw, 0.0, 1.0);
}
float Disc(vec2 p, vec2 c, float r, float fw) { return clamp((r - length(p - c)) / fw + 0.5, 0.0, 1.0); }

// The texture inputs every surface uses: noise at 0.1 m (d1), 0.8 m (d2) and 0.0125 m (d3)
// texels, and two layers of small spots: dark (gaps between tufts, clods) and light
// (flowers, stones, lit leaves).
struct Tex {
  vec4 d1;
  vec4 d2;
  vec4 d3;
  float dark;
  float light;
};
// One spot per `cell` with probability `density`, radius about r, inside its cell; it
// fades once a pixel is larger than the spot (no aliasing from far away).
float Speckle(vec2 P, float cell, float density, float r, uint salt, float fw) {
  ivec2 c = ivec2(floor(P / cell));
  uint h = Hash2(c, salt);
  vec2 jitter = vec2(float(h & 255u), float((h >> 8) & 255u)) * (1.0 / 255.0) - 0.5;
  float rr = r * (0.6 + 0.8 * float((h >> 16) & 255u) * (1.0 / 255.0));
  vec2 centre = (vec2(c) + 0.5 + jitter * (1.0 - 2.8 * r / cell)) * cell;
  float keep = float(h >> 24) * (1.0 / 255.0) < density ? 1.0 : 0.0;
  return keep * clamp((rr - length(P - centre)) / fw + 0.5, 0.0, 1.0) * clamp(3.0 - 2.0 * fw / rr, 0.0, 1.0);
}
// Sharpened noise: flat areas with steep edges, so that small features have corners.
float Sharp(float n) { return smoothstep(0.3, 0.7, n); }

// One tree per cell with probability `density`, its crown inside its cell. .rgb crown
// colour, .a coverage.
vec4 Trees(vec2 P, float cell, float density, float rmin, float rmax, uint salt, float fw, Tex t) {
  ivec2 c = ivec2(floor(P / cell));
  uint h = Hash2(c, salt);
  uint h2 = Hash(h ^ 0x2545f491u);
  float r = mix(rmin, rmax, float(h2 & 255u) * (1.0 / 255.0));
  float jit = 0.5 * cell - 1.12 * r;
  vec2 centre = (vec2(c) + 0.5) * cell +
                (vec2(float((h2 >> 8) & 255u), float((h2 >> 16) & 255u)) * (1.0 / 255.0) - 0.5) * 2.0 * jit;
  vec2 d = (P - centre) / r;
  float present = U(h) < density ? 1.0 : 0.0;
  // An irregular crown edge (cheap: a quadrupole and the leaf noise), a lit sphere, leaves.
  float q1 = float(h & 255u) * (1.0 / 128.0) - 1.0;
  float edge = 1.0 + 0.12 * q1 * (d.x * d.x - d.y * d.y) + 0.1 * (1.0 - q1 * q1) * d.x * d.y - 0.18 * t.d1.b;
  float cov = present * clamp((edge - length(d)) * r / fw + 0.5, 0.0, 1.0);
  float lit = clamp(0.62 + 0.45 * dot(d, kSunDir) + 0.25 * sqrt(max(0.0, 1.0 - dot(d, d))), 0.25, 1.2);
  float species = float(h2 >> 24) * (1.0 / 255.0);
  vec3 green = species < 0.15 ? vec3(0.26, 0.33, 0.14) : mix(vec3(0.09, 0.17, 0.06), vec3(0.17, 0.27, 0.09), species);
  float leaves = (0.6 + 0.7 * Sharp(t.d1.a)) * (0.85 + 0.3 * t.d3.a) * (1.0 - 0.5 * t.dark) + 0.5 * t.light;
  return vec4(green * lit * leaves, cov);
}

float GridLine(int i, uint salt) { return float(i) * 400.0 + (U(Hash(uint(i) * 0x9e3779b1u ^ salt)) - 0.5) * 120.0; }
// The block [a, b] along one axis that holds x, and its index.
int GridCell(float x, uint salt, out float a, out float b) {
  int i = int(floor(x / 400.0));
  float lm = GridLine(i - 1, salt), l0 = GridLine(i, salt), l1 = GridLine(i + 1, salt), l2 = GridLine(i + 2, salt);
  if (x < l0) { a = lm; b = l0; return i - 1; }
  if (x >= l1) { a = l1; b = l2; return i + 1; }
  a = l0; b = l1;
  return i;
}

vec3 Grass(Tex t, float tone) {
  vec3 g = mix(vec3(0.22, 0.33, 0.12), vec3(0.33, 0.41, 0.17), clamp(t.d2.r * 0.8 + tone * 0.4, 0.0, 1.0));
  g *= (0.72 + 0.4 * t.d1.g) * (0.7 + 0.5 * Sharp(t.d3.r));
  g *= 1.0 - 0.45 * t.dark;
  return mix(g, vec3(0.62, 0.62, 0.42), 0.6 * t.light);
}
vec3 Soil(Tex t) {
  vec3 s = mix(vec3(0.40, 0.31, 0.22), vec3(0.50, 0.40, 0.29), t.d2.g) * (0.78 + 0.35 * t.d1.r) * (0.75 + 0.4 * Sharp(t.d3.g));
  s *= 1.0 - 0.35 * t.dark;
  return mix(s, vec3(0.62, 0.58, 0.52), 0.7 * t.light);
}
vec3 Asphalt(Tex t, float tone) {
  vec3 a = vec3(0.20, 0.20, 0.21) * (0.8 + 0.3 * tone) * (0.8 + 0.3 * Sharp(t.d3.g)) * (0.92 + 0.16 * t.d1.b) +
           0.05 * (t.d2.b - 0.5);
  return a * (1.0 + 0.6 * t.light) * (1.0 - 0.3 * t.dark);
}
vec3 Concrete(Tex t) {
  return vec3(0.58, 0.57, 0.53) * (0.86 + 0.2 * t.d1.g) * (0.88 + 0.2 * Sharp(t.d3.b)) * (1.0 - 0.2 * t.dark);
}

const vec3 kRoofs[6] = vec3[6](vec3(0.24, 0.24, 0.26), vec3(0.36, 0.25, 0.18), vec3(0.56, 0.29, 0.21),
                               vec3(0.55, 0.55, 0.54), vec3(0.29, 0.32, 0.37), vec3(0.20, 0.28, 0.22));
const vec3 kCars[7] = vec3[7](vec3(0.85, 0.85, 0.86), vec3(0.07, 0.07, 0.08), vec3(0.55, 0.56, 0.58),
                              vec3(0.60, 0.08, 0.07), vec3(0.10, 0.18, 0.45), vec3(0.35, 0.36, 0.38), vec3(0.70, 0.68, 0.62));

// A car (length along y): body, darker windows, .a coverage.
vec4 Car(vec2 p, vec2 lo, vec2 size, uint h, float fw) {
  float cov = Rect(p, lo, lo + size, fw);
  vec3 body = kCars[int(h % 7u)];
  float t = (p.y - lo.y) / size.y;
  float glass = Band(t, 0.22, 0.38, fw / size.y) + Band(t, 0.72, 0.84, fw / size.y);
  vec3 c = mix(body, vec3(0.05, 0.06, 0.07), 0.85 * clamp(glass, 0.0, 1.0) * Band(p.x, lo.x + 0.2, lo.x + size.x - 0.2, fw));
  return vec4(c, cov);
}

vec3 Residential(vec2 L, vec2 S0, uint bh, float fw, Tex t, out float tree_ok) {
  bool swap = (bh & 1u) == 1u;
  vec2 p = swap ? L.yx : L;
  vec2 S = swap ? S0.yx : S0;
  vec2 sh = swap ? kShadow.yx : kShadow;
  const float kStreet = 10.0, kDepth = 30.0, kPeriod = 70.0, kFront = 22.0;
  float v = p.y - 7.0;
  float k = floor(v / kPeriod);
  float w = v - k * kPeriod;
  float u = p.x - 7.0;
  float j = floor(u / kFront);
  float lu = u - j * kFront;
  bool facing_up = w < kStreet + kDepth;
  float df = facing_up ? w - kStreet : kPeriod - w;  // distance from the lot's street edge
  uint lh = Hash2(ivec2(int(j), int(k) * 2 + (facing_up ? 0 : 1)), bh ^ 0x632be5abu);
  uint lh2 = Hash(lh + 1u);
  float r1 = U(lh), r2 = float(lh2 & 255u) / 255.0, r3 = float((lh2 >> 8) & 255u) / 255.0, r4 = float((lh2 >> 16) & 255u) / 255.0;
  vec3 c = Grass(t, r1) * (0.92 + 0.16 * Stripes(p.x + 0.3 * r2, 1.6, 0.8, fw) * step(0.6, r3));
  tree_ok = 1.0;
  // Lots only where a whole row fits before the far road.
  bool lots = (k * kPeriod + kPeriod + 7.0 < S.y - 7.0) && (u > 0.0) && (j * kFront + kFront + 7.0 < S.x - 7.0);
  if (w < kStreet && v > 0.0 && v < S.y - 14.0) {
    // Minor street: sidewalks, kerbs, asphalt, manholes.
    float side = min(w, kStreet - w);
    c = side < 1.6 ? Concrete(t) * (side < 0.25 ? 0.8 : 1.0) : Asphalt(t, r4);
    c *= 1.0 - 0.5 * Disc(vec2(lu, w), vec2(11.0, 3.5), 0.35, fw);
    tree_ok = 0.0;
    return c;
  }
  if (!lots) return c;
  // House: w x d metres, set back from the street, ridge along the street.
  float hw = 10.0 + 5.0 * r1, hd = 8.0 + 4.0 * r2, sb = 6.0 + 3.0 * r3, so = 2.0 + (kFront - hw - 4.0) * r4;
  vec2 lp = vec2(lu, df);
  vec2 lo = vec2(so, sb), hi = vec2(so + hw, sb + hd);
  // The shadow offset in lot coordinates (a lot facing down mirrors y).
  vec2 lsh = vec2(sh.x, facing_up ? sh.y : -sh.y) * (5.0 + 2.0 * r2);
  float shadow = Rect(lp - lsh, lo, hi, fw);
  // Drive and car.
  float drive = Rect(lp, vec2(so + 0.4, -0.1), vec2(so + 4.0, sb), fw);
  c = mix(c, Concrete(t), drive);
  uint ch = Hash(lh + 7u);
  if (U(ch) < 0.6) {
    vec4 car = Car(lp, vec2(so + 1.3, 0.8 + 1.5 * float(ch & 255u) / 255.0), vec2(1.8, 4.5), ch >> 8, fw);
    c = mix(c, car.rgb, car.a);
  }
  // Pool in a few back yards, a shed in others.
  if (r3 > 0.93) c = mix(c, vec3(0.25, 0.62, 0.72) * (0.9 + 0.2 * t.d1.a), Rect(lp, vec2(so + 1.0, sb + hd + 4.0), vec2(so + 7.0, sb + hd + 8.0), fw));
  else if (r3 < 0.3) c = mix(c, vec3(0.5, 0.45, 0.4) * (1.0 - 0.3 * step(so + 2.0, lu)), Rect(lp, vec2(so + 0.5, kDepth - 5.0), vec2(so + 3.5, kDepth - 2.5), fw));
  // Fences on the back and one side.
  if (r4 > 0.35) c = mix(c, vec3(0.45, 0.38, 0.28), max(Band(df, kDepth - 0.12, kDepth, fw), Band(lu, 0.0, 0.1, fw)));
  c *= 1.0 - 0.5 * shadow;
  // Gable roof: two halves, lit and shaded, shingle courses, a ridge.
  float roof = Rect(lp, lo, hi, fw);
  vec3 rc = kRoofs[int(Hash(lh + 5u) % 6u)];
  float half_lit = (df < sb + 0.5 * hd) == facing_up ? 0.72 : 1.05;
  vec3 rcol = rc * half_lit * (0.9 + 0.15 * Stripes(df, 0.33, 0.12, fw)) * (0.88 + 0.2 * t.d1.r) * (0.9 + 0.15 * Sharp(t.d3.b));
  rcol *= 1.0 - 0.5 * Band(df, sb + 0.5 * hd - 0.15, sb + 0.5 * hd + 0.15, fw);
  // A chimney and a roof vent.
  rcol = mix(rcol, vec3(0.35, 0.3, 0.28), Rect(lp, vec2(so + 0.7 * hw, sb + 0.2 * hd), vec2(so + 0.7 * hw + 0.9, sb + 0.2 * hd + 0.9), fw));
  rcol = mix(rcol, vec3(0.12), Disc(lp, vec2(so + 0.3 * hw, sb + 0.7 * hd), 0.2, fw));
  c = mix(c, rcol, roof);
  tree_ok = 1.0 - max(roof, drive);
  return c;
}

vec3 Industrial(vec2 L, vec2 S, uint bh, float fw, Tex t, out float tree_ok) {
  vec2 half_size = 0.5 * S;
  vec2 quad = step(half_size, L);
  vec2 pl = L - quad * half_size;
  uint ph = Hash2(ivec2(quad), bh ^ 0x85ebca6bu);
  uint ph2 = Hash(ph + 1u);
  float r1 = U(ph), r2 = float(ph2 & 255u) / 255.0, r3 = float((ph2 >> 8) & 255u) / 255.0, r4 = float((ph2 >> 16) & 255u) / 255.0;
  tree_ok = 0.0;
  // Service road between the parcels, verges by the roads.
  vec2 edge = min(pl, half_size - pl);
  float e = min(edge.x, edge.y);
  if (e < 3.5 && (quad.x > 0.0 || quad.y > 0.0)) return Asphalt(t, r2);
  if (e < 9.0) { tree_ok = 0.4; return Grass(t, r3); }
  // Building in one corner of the parcel.
  vec2 inner = half_size - 18.0;
  vec2 bsize = inner * vec2(0.55 + 0.35 * r1, 0.5 + 0.35 * r2);
  vec2 blo = vec2(9.0) + (inner - bsize) * vec2(step(0.5, r3), step(0.5, r4));
  vec2 bhi = blo + bsize;
  float height = 8.0 + 6.0 * r2;
  float shadow = Rect(pl - kShadow * height, blo, bhi, fw);
  // Car park: rows of stalls with painted lines, cars in some stalls.
  vec2 pp = pl - 9.0;
  float row = floor(pp.y / 18.0);
  float wy = pp.y - row * 18.0;
  vec3 c = Asphalt(t, 0.6 + 0.4 * r4);
  if (wy < 5.5 || wy >= 12.5) {
    c = mix(c, vec3(0.82, 0.82, 0.78), Stripes(pp.x, 2.7, 0.12, fw) * (1.0 - Band(wy, 5.35, 12.65, fw)));
    float si = floor(pp.x / 2.7);
    uint sh2 = Hash2(ivec2(int(si), int(row) * 2 + (wy < 5.5 ? 0 : 1)), ph);
    if (U(sh2) < 0.25 + 0.4 * r3) {
      float y0 = wy < 5.5 ? 0.5 : 13.0;
      vec4 car = Car(vec2(pp.x - si * 2.7, wy), vec2(0.45, y0), vec2(1.8, 4.5), sh2 & 255u, fw);
      c = mix(c, car.rgb, car.a);
    }
  } else {
    // Arrows and oil stains in the aisles.
    c *= 1.0 - 0.3 * Sharp(t.d2.a) * Sharp(t.d1.b);
  }
  c *= 1.0 - 0.55 * shadow;
  // Flat roof: membrane with seams, a parapet, plant and skylights.
  float roof = Rect(pl, blo, bhi, fw);
  vec2 rp = pl - blo;
  vec3 rcol = mix(vec3(0.55, 0.56, 0.57), vec3(0.80, 0.80, 0.78), r1) * (0.9 + 0.12 * t.d1.r) * (0.95 + 0.1 * t.d2.g) * (1.0 - 0.15 * t.dark);
  rcol *= 1.0 - 0.12 * Stripes(rp.x, 7.5, 0.15, fw);
  vec2 cellc = floor(rp / 12.0);
  uint hh = Hash2(ivec2(cellc), ph ^ 0x27d4eb2fu);
  vec2 ulo = cellc * 12.0 + vec2(3.0 + 5.0 * float(hh & 255u) / 255.0, 3.0 + 6.0 * float((hh >> 8) & 255u) / 255.0);
  float kind = float(hh >> 24) / 255.0;
  if (kind < 0.45) {
    rcol *= 1.0 - 0.45 * Rect(rp - vec2(0.8, 1.6), ulo, ulo + vec2(3.0, 2.0), fw);
    rcol = mix(rcol, vec3(0.72, 0.73, 0.74) * (0.9 + 0.2 * Stripes(rp.x, 0.4, 0.2, fw)), Rect(rp, ulo, ulo + vec2(3.0, 2.0), fw));
  } else if (kind < 0.75) {
    rcol = mix(rcol, vec3(0.18, 0.22, 0.26), Rect(rp, ulo, ulo + vec2(2.0, 1.2), fw));
  }
  vec2 redge = min(rp, bsize - rp);
  rcol *= 1.0 - 0.3 * Band(min(redge.x, redge.y), -1.0, 0.5, fw);
  return mix(c, rcol, roof);
}

vec3 Farm(vec2 L, vec2 S, uint bh, float fw, Tex t, vec2 P, out float tree_ok, out float tree_density) {
  uint bh1 = Hash(bh ^ 0x1u), bh2 = Hash(bh ^ 0x2u);
  float xs = S.x * (0.3 + 0.4 * float(bh1 & 255u) / 255.0);
  bool ysplit = float((bh1 >> 8) & 255u) / 255.0 < 0.6;
  float ys = ysplit ? S.y * (0.35 + 0.3 * float((bh1 >> 16) & 255u) / 255.0) : 1e9;
  ivec2 pi = ivec2(L.x > xs ? 1 : 0, L.y > ys ? 1 : 0);
  uint ph = Hash2(pi, bh ^ 0xcc9e2d51u);
  int crop = int(ph % 6u);
  bool along_x = ((ph >> 4) & 1u) == 1u;
  float a = along_x ? L.y : L.x;   // across the rows
  float r1 = float((ph >> 8) & 255u) / 255.0, r2 = float((ph >> 16) & 255u) / 255.0;
  tree_ok = 0.0;
  tree_density = 0.0;
  vec3 soil = Soil(t);
  vec3 c;
  if (crop == 0) {
    // Row crop (30-inch rows) with gaps, tramlines.
    float width = mix(0.12, 0.55, r1);
    float plant = Stripes(a, 0.76, width, fw) * step(0.3, 0.6 * t.d1.b + 0.4 * t.d2.a);
    vec3 leaf = mix(vec3(0.14, 0.28, 0.08), vec3(0.26, 0.40, 0.12), t.d1.g) * (0.75 + 0.45 * Sharp(t.d3.r)) * (1.0 - 0.4 * t.dark);
    c = mix(soil, leaf, plant);
    c = mix(c, soil * 0.9, Stripes(a + 3.0, 27.0, 0.5, fw) + Stripes(a + 1.2, 27.0, 0.5, fw));
  } else if (crop == 1) {
    // Cereal: drill rows, tramline pairs every 24 m, wind-laid patches.
    vec3 base = mix(vec3(0.43, 0.47, 0.21), vec3(0.64, 0.56, 0.31), r1);
    c = base * (0.88 + 0.24 * t.d2.g) * (0.85 + 0.25 * t.d1.g) * (0.8 + 0.3 * Sharp(t.d3.g)) * (0.92 + 0.16 * Stripes(a, 0.15, 0.07, fw));
    c *= (1.0 - 0.3 * t.dark) * (1.0 + 0.25 * t.light);
    c *= 1.0 - 0.28 * (Stripes(a, 24.0, 0.45, fw) + Stripes(a - 1.8, 24.0, 0.45, fw));
    c *= 1.0 + 0.18 * smoothstep(0.78, 0.9, t.d2.b);
  } else if (crop == 2) {
    // Ploughed: furrows and clods.
    c = soil * (0.78 + 0.35 * Stripes(a, 0.36, 0.17, fw)) * (0.8 + 0.35 * Sharp(t.d3.a)) * (0.9 + 0.2 * t.d1.a);
  } else if (crop == 3) {
    // Pasture, worn patches.
    c = Grass(t, r2) * (0.85 + 0.25 * t.d3.b);
    c = mix(c, soil, 0.5 * smoothstep(0.85, 0.95, t.d2.a));
    tree_ok = 1.0;
    tree_density = 0.06;
  } else if (crop == 4) {
    // Orchard: trees on a grid over mown grass.
    c = Grass(t, 0.3) * (0.9 + 0.15 * Stripes(a, 6.0, 3.0, fw));
    vec4 ts = Trees(P - kShadow * 4.0, 6.0, 0.95, 1.6, 2.2, ph, fw, t);
    c *= 1.0 - 0.45 * ts.a;
    vec4 tr = Trees(P, 6.0, 0.95, 1.6, 2.2, ph, fw, t);
    c = mix(c, tr.rgb, tr.a);
  } else {
    // Hay: mown swaths and windrows.
    c = mix(vec3(0.42, 0.46, 0.22), vec3(0.55, 0.55, 0.30), r1) * (0.88 + 0.2 * Stripes(a, 6.0, 3.0, fw)) * (0.82 + 0.3 * t.d1.g) * (0.8 + 0.3 * Sharp(t.d3.a));
    c = mix(c, vec3(0.50, 0.47, 0.27) * (0.7 + 0.5 * Sharp(t.d3.g)), (r2 < 0.5 ? 1.0 : 0.0) * Stripes(a + 2.0, 6.0, 1.1, fw));
  }
  // Parcel edges: a track or a hedgerow.
  float db = min(abs(L.x - xs), abs(L.y - ys));
  bool hedge = float((bh2 & 255u)) / 255.0 < 0.5;
  if (hedge) {
    // A hedgerow: a band of shrubs of varying width.
    vec3 shrub = vec3(0.10, 0.18, 0.07) * (0.5 + 0.9 * Sharp(t.d2.g)) * (0.7 + 0.5 * Sharp(t.d1.a)) * (1.0 - 0.4 * t.dark) + 0.15 * t.light;
    c = mix(c, shrub, Band(db, -1.0, 2.5 * (0.6 + 0.8 * t.d2.r), fw));
  } else {
    c = mix(c, soil * 1.1, Band(db, -1.0, 1.6, fw));
  }
  // A farmstead in a corner of some blocks.
  if (float((bh2 >> 8) & 255u) / 255.0 < 0.35) {
    vec2 fp = L - vec2(10.0, 10.0);
    float yard = Rect(fp, vec2(0.0), vec2(80.0, 60.0), fw);
    c = mix(c, vec3(0.55, 0.52, 0.46) * (0.8 + 0.3 * t.d1.b) * (0.85 + 0.3 * Sharp(t.d3.r)) * (1.0 - 0.3 * t.dark) + 0.2 * t.light, yard);
    vec2 blo = vec2(8.0, 30.0), bsz = vec2(26.0, 14.0);
    float shadow = Rect(fp - kShadow * 7.0, blo, blo + bsz, fw) + Disc(fp - kShadow * 12.0, vec2(50.0, 33.0), 3.0, fw);
    c *= 1.0 - 0.5 * clamp(shadow, 0.0, 1.0);
    vec3 barn = (((bh2 >> 16) & 1u) == 0u ? vec3(0.55, 0.16, 0.12) : vec3(0.62, 0.63, 0.64)) * (0.9 + 0.12 * Stripes(fp.x, 0.9, 0.3, fw));
    barn *= fp.y < blo.y + 0.5 * bsz.y ? 1.05 : 0.75;
    c = mix(c, barn, Rect(fp, blo, blo + bsz, fw));
    float silo = Disc(fp, vec2(50.0, 33.0), 3.0, fw);
    c = mix(c, vec3(0.72, 0.72, 0.70) * (0.75 + 0.35 * dot((fp - vec2(50.0, 33.0)) / 3.0, kSunDir)), silo);
    vec2 hlo = vec2(10.0, 6.0);
    c = mix(c, kRoofs[int(bh % 6u)] * (fp.x < hlo.x + 6.0 ? 1.0 : 0.75), Rect(fp, hlo, hlo + vec2(12.0, 10.0), fw));
    tree_ok *= 1.0 - yard;
  }
  return c;
}

vec3 Forest(vec2 L, uint bh, float fw, Tex t, vec2 P) {
  vec3 floor_c = vec3(0.07, 0.11, 0.05) * (0.7 + 0.6 * t.d2.r) * (0.7 + 0.5 * Sharp(t.d1.b)) * (1.0 + 1.5 * t.light);
  // Two layers of crowns on different grids, so the canopy shows no lattice.
  vec4 t2 = Trees(P + vec2(2.3, 1.1), 6.7, 0.7, 1.8, 3.0, bh ^ 0x2f8a6b1du, fw, t);
  vec3 c = mix(floor_c, t2.rgb * 0.85, t2.a);
  vec4 tr = Trees(P, 4.6, 0.8, 1.2, 2.0, bh ^ 0x4cf5ad43u, fw, t);
  c = mix(c * (1.0 - 0.35 * tr.a * step(tr.a, 0.99)), tr.rgb, tr.a);
  // A forest track.
  uint th = Hash(bh ^ 0x5u);
  if ((th & 1u) == 0u) {
    float x0 = 60.0 + 200.0 * float((th >> 8) & 255u) / 255.0;
    float wig = x0 + 12.0 * sin(L.y / 37.0 + float(bh & 63u));
    c = mix(c, vec3(0.42, 0.36, 0.27) * (0.75 + 0.4 * t.d1.r) * (0.85 + 0.3 * Sharp(t.d3.g)) * (1.0 - 0.3 * t.dark), Band(L.x, wig - 1.6, wig + 1.6, fw));
  }
  // Clearings.
  c = mix(c, Grass(t, 0.6), smoothstep(0.86, 0.9, t.d2.a));
  return c;
}

vec3 Road(vec3 c, float d, float s, bool junction, float fw, Tex t, float tone) {
  // Asphalt 8 m, gravel shoulders to 5.5 m from the centre line; edge lines, dashed centre.
  float ad = abs(d);
  vec3 road = Asphalt(t, tone);
  if (!junction) {
    road = mix(road, vec3(0.80, 0.80, 0.77) * (0.85 + 0.2 * t.d3.r), Band(ad, 3.55, 3.7, fw));
    road = mix(road, vec3(0.78, 0.64, 0.22), Band(ad, -0.07, 0.07, fw) * Stripes(s, 12.0, 3.0, fw));
  }
  vec3 gravel = vec3(0.52, 0.49, 0.43) * (0.7 + 0.45 * t.d1.a) * (0.75 + 0.4 * Sharp(t.d3.g)) * (1.0 - 0.4 * t.dark) + 0.25 * t.light;
  c = mix(c, gravel, Band(ad, -1.0, 5.5, fw));
  return mix(c, road, Band(ad, -1.0, 4.0, fw));
}

// The block [a, b] x [c, d] between major roads that holds P: P relative to its corner,
// its size, its index and hash.
void BlockAt(vec2 P, out vec2 L, out vec2 S, out ivec2 block, out uint bh) {
  float ax, bx, ay, by;
  int ix = GridCell(P.x, u_seed.x, ax, bx);
  int iy = GridCell(P.y, u_seed.y, ay, by);
  L = P - vec2(ax, ay);
  S = vec2(bx - ax, by - ay);
  block = ivec2(ix, iy);
  bh = Hash2(block, u_seed.z);
}

// The block's land use: 0 farmland, 1 residential, 2 industrial, 3 woodland, 4 meadow.
// From its hash and the smooth urbanisation / woodland fields at its centre, so that
// towns and woods cluster.
int ZoneOf(vec2 P, vec2 L, vec2 S, uint bh) {
  vec4 mc = textureLod(u_macro, (P - L + 0.5 * S) * (1.0 / 4800.0) + vec2(0.13, 0.71), 0.0);
  float urban = mc.g, wood = mc.b;
  float zr = U(Hash(bh ^ 0xabcdu));
  if (urban > 0.78) return zr < 0.65 ? 1 : 2;
  if (urban > 0.66) return zr < 0.5 ? 1 : 0;
  if (wood > 0.68) return 3;
  if (zr < 0.12) return 4;
  return 0;
}

// The zone-id pass: the zone of the ground at q, 5 where the ray misses the world.
int GroundZone(vec2 q, bool inside) {
  if (!inside) return 5;
  vec2 P = q + u_cam;
  vec2 L, S;
  ivec2 block;
  uint bh;
  BlockAt(P, L, S, block, bh);
  return ZoneOf(P, L, S, bh);
}

vec3 Ground(vec2 q) {
  vec2 P = q + u_cam;
  float fw = max(max(length(dFdx(q)), length(dFdy(q))), 1e-3);
  // Noise at many scales, all sampled here, outside any branch, with mipmaps.
  // The detail lookups are rotated against each other so that their tiles never line up.
  vec4 ma = texture(u_macro, P * (1.0 / 4800.0) + vec2(0.13, 0.71));
  Tex t;
  t.d1 = texture(u_detail, mat2(0.866, 0.5, -0.5, 0.866) * P * (1.0 / 51.2));   // 0.1 m texels
  t.d2 = texture(u_detail, P * (1.0 / 409.6) + 0.37);                           // 0.8 m texels
  t.d3 = t.d1.wzxy;
  t.dark = Speckle(P, 0.23, 0.55, 0.05, u_seed.x ^ 0x3c6ef372u, fw);
  t.light = Speckle(P, 0.53, 0.3, 0.06, u_seed.y ^ 0xa54ff53au, fw);
  // Blocks between the major roads.
  vec2 L, S;
  ivec2 block;
  uint bh;
  BlockAt(P, L, S, block, bh);
#ifdef GENERATED_ZONE
  // This pass draws one land use (the zone-id pass chose the pixels).
  const int zone = GENERATED_ZONE;
#else
  int zone = ZoneOf(P, L, S, bh);
#endif
  float tree_ok = 0.0;
  float tree_density = 0.0;
  vec3 c;
  if (zone == 1) {
    c = Residential(L, S, bh, fw, t, tree_ok);
    tree_density = 0.35;
  } else if (zone == 2) {
    c = Industrial(L, S, bh, fw, t, tree_ok);
    tree_density = 0.3;
  } else if (zone == 3) {
    c = Forest(L, bh, fw, t, P);
  } else if (zone == 4) {
    c = Grass(t, 0.7) * (0.9 + 0.2 * t.d3.g);
    c = mix(c, vec3(0.55, 0.5, 0.4) * (0.8 + 0.3 * t.d1.r) * (1.0 - 0.3 * t.dark), Band(abs(L.x - L.y * S.x / S.y), -1.0, 1.2, fw));
    tree_ok = 1.0;
    tree_density = 0.3;
  } else {
    c = Farm(L, S, bh, fw, t, P, tree_ok, tree_density);
  }
  // Scattered trees with their shadows.
  if (zone != 3) {
    uint ts = bh ^ 0x165667b1u;
    vec4 shade = Trees(P - kShadow * 7.0, 11.0, tree_density, 1.5, 4.0, ts, fw, t);
    c *= 1.0 - 0.45 * shade.a * tree_ok;
    vec4 tr = Trees(P, 11.0, tree_density, 1.5, 4.0, ts, fw, t);
    c = mix(c, tr.rgb, tr.a * tree_ok);
  }
  // Lakes and a meandering river, with muddy shores, ripples and glints.
  // (Distance measured north-south: the river narrows a little where it runs north.)
  float ry = u_river.x + 220.0 * sin(P.x / 900.0 + u_river.y) + 110.0 * sin(P.x / 370.0 + u_river.z);
  float river = abs(P.y - ry) - u_river.w * (0.85 + 0.3 * t.d2.r);
  float lake = (ma.a - 0.075) * 900.0;  // ~ metres from the shore
  float wd = min(river, lake);          // < 0 in the water
  if (wd < 12.0) {
    vec3 water = mix(vec3(0.06, 0.12, 0.14), vec3(0.12, 0.19, 0.17), clamp(1.0 + wd / 8.0, 0.0, 1.0));
    water *= (0.88 + 0.12 * t.d2.a) * (0.9 + 0.15 * Sharp(t.d1.b));
    water *= 0.94 + 0.12 * Stripes(0.8 * P.x + 0.6 * P.y + 3.0 * t.d2.r, 1.3, 0.5, fw);
    water += vec3(0.45) * t.light * step(0.75, t.d1.a);
    vec3 shore = Soil(t) * 0.95;
    c = mix(c, shore, Band(wd, -100.0, 3.0 + 3.0 * t.d2.b, fw));
    c = mix(c, water, Band(wd, -1e9, 0.0, fw));
  }
  // Major roads (bridges over the water), where their segments exist.
  // A segment exists unless the low byte of its hash says otherwise (12 % are missing).
  uint rs = u_seed.w;
  uint hv0 = Hash2(block, rs), hv1 = Hash2(block + ivec2(1, 0), rs), hh1 = Hash2(block + ivec2(0, 1), rs);
  float dl = (hv0 & 255u) >= 31u ? L.x : 1e9;
  float dr = (hv1 & 255u) >= 31u ? S.x - L.x : 1e9;
  float db = ((hv0 >> 8) & 255u) >= 31u ? L.y : 1e9;
  float dt = ((hh1 >> 8) & 255u) >= 31u ? S.y - L.y : 1e9;
  float dv = min(dl, dr), dh = min(db, dt);
  bool junction = dv < 6.0 && dh < 6.0;
  float tone = U(bh);
  if (dv < 6.0) c = Road(c, dv, P.y, junction, fw, t, tone);
  if (dh < 6.0) c = Road(c, dh, P.x, junction, fw, t, tone);
  // Regional tone.
  c *= 0.92 + 0.16 * ma.r;
  return clamp(c, 0.0, 1.0).bgr;
}
