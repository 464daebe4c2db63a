#include "isomesh/field/perlin_noise.h"

#include <cmath>

namespace isomesh {

namespace detail {
std::uint64_t splitmix64(std::uint64_t& state) {
  // S. Vigna, splitmix64 (public domain): Weyl sequence plus a 64-bit mixer.
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace detail

namespace {

// The 12 edge directions of the cube, padded to 16 with (1,1,0), (−1,1,0),
// (0,−1,1), (0,−1,−1) as in Perlin 2002 so that a hash & 15 picks one.
constexpr double kGradients[16][3] = {
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {1, 1, 0}, {-1, 1, 0}, {0, -1, 1}, {0, -1, -1}};

// Perlin's improved noise reaches about ±1.0363537 (found by gradient ascent
// from 4·10⁶ random starts over 20 seeds; the maxima sit at a cell's mid-plane).
// Dividing by 1.0364 keeps the noise within [−1, 1].
constexpr double kNormalize = 1.0 / 1.0364;

inline double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
inline double fade_derivative(double t) { return 30.0 * t * t * (t * (t - 2.0) + 1.0); }
inline double lerp(double t, double a, double b) { return a + t * (b - a); }

// Integer cell (wrapped to 0..255) and the fraction within it.
// (Truncation and a fix-up instead of std::floor, which is a library call
// without SSE4.1.) From 2⁵² on every double is a whole number: the fraction
// is 0 and the cell is x modulo 256, taken exactly by fmod, since converting
// such an x to an integer may overflow (a fuzzed scene with bounds of 1e27
// found that). Infinities and NaN fall in cell 0.
inline int cell(double x, double& frac) {
  constexpr double kWhole = 4503599627370496.0;  // 2^52
  if (!(std::abs(x) < kWhole)) {
    frac = 0.0;
    if (!std::isfinite(x)) return 0;
    const double m = std::fmod(x, 256.0);
    return static_cast<int>(m < 0.0 ? m + 256.0 : m) & 255;
  }
  std::int64_t i = static_cast<std::int64_t>(x);
  if (x < static_cast<double>(i)) --i;
  frac = x - static_cast<double>(i);
  return static_cast<int>(i & 255);
}

}  // namespace

PerlinNoise::PerlinNoise(std::uint64_t seed) : seed_(seed) {
  std::array<std::uint8_t, 256> p;
  for (int i = 0; i < 256; ++i) p[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  // Fisher–Yates with splitmix64; the modulo bias (< 2⁻⁵⁵) is irrelevant.
  std::uint64_t state = seed;
  for (std::size_t i = 255; i > 0; --i) {
    const std::size_t j = static_cast<std::size_t>(detail::splitmix64(state) % (i + 1));
    std::swap(p[i], p[j]);
  }
  for (std::size_t i = 0; i < 512; ++i) perm_[i] = p[i & 255];
}

double PerlinNoise::value(const Vec3& p) const {
  double x, y, z;
  const int X = cell(p.x, x), Y = cell(p.y, y), Z = cell(p.z, z);
  const double u = fade(x), v = fade(y), w = fade(z);
  const int A = perm_[X] + Y, AA = perm_[A] + Z, AB = perm_[A + 1] + Z;
  const int B = perm_[X + 1] + Y, BA = perm_[B] + Z, BB = perm_[B + 1] + Z;
  auto grad = [](int hash, double gx, double gy, double gz) {
    const double* g = kGradients[hash & 15];
    return g[0] * gx + g[1] * gy + g[2] * gz;
  };
  return kNormalize *
         lerp(w,
              lerp(v, lerp(u, grad(perm_[AA], x, y, z), grad(perm_[BA], x - 1, y, z)),
                   lerp(u, grad(perm_[AB], x, y - 1, z), grad(perm_[BB], x - 1, y - 1, z))),
              lerp(v, lerp(u, grad(perm_[AA + 1], x, y, z - 1), grad(perm_[BA + 1], x - 1, y, z - 1)),
                   lerp(u, grad(perm_[AB + 1], x, y - 1, z - 1), grad(perm_[BB + 1], x - 1, y - 1, z - 1))));
}

double PerlinNoise::value(const Vec3& p, Vec3& gradient) const {
  double x, y, z;
  const int X = cell(p.x, x), Y = cell(p.y, y), Z = cell(p.z, z);
  const double u = fade(x), v = fade(y), w = fade(z);
  const double du = fade_derivative(x), dv = fade_derivative(y), dw = fade_derivative(z);
  const int A = perm_[X] + Y, AA = perm_[A] + Z, AB = perm_[A + 1] + Z;
  const int B = perm_[X + 1] + Y, BA = perm_[B] + Z, BB = perm_[B + 1] + Z;
  // Corner c = (i, j, k): gradient g_c and value n_c = g_c · (x − i, y − j, z − k).
  const double* g000 = kGradients[perm_[AA] & 15];
  const double* g100 = kGradients[perm_[BA] & 15];
  const double* g010 = kGradients[perm_[AB] & 15];
  const double* g110 = kGradients[perm_[BB] & 15];
  const double* g001 = kGradients[perm_[AA + 1] & 15];
  const double* g101 = kGradients[perm_[BA + 1] & 15];
  const double* g011 = kGradients[perm_[AB + 1] & 15];
  const double* g111 = kGradients[perm_[BB + 1] & 15];
  auto dot = [](const double* g, double a, double b, double c) { return g[0] * a + g[1] * b + g[2] * c; };
  const double n000 = dot(g000, x, y, z), n100 = dot(g100, x - 1, y, z);
  const double n010 = dot(g010, x, y - 1, z), n110 = dot(g110, x - 1, y - 1, z);
  const double n001 = dot(g001, x, y, z - 1), n101 = dot(g101, x - 1, y, z - 1);
  const double n011 = dot(g011, x, y - 1, z - 1), n111 = dot(g111, x - 1, y - 1, z - 1);

  // n = Σ_c w_c(u, v, w) n_c with trilinear weights; expand as a polynomial
  // in u, v, w to differentiate: n = n000 + k1 u + k2 v + k3 w + k4 uv + k5 vw + k6 wu + k7 uvw.
  const double k1 = n100 - n000, k2 = n010 - n000, k3 = n001 - n000;
  const double k4 = n000 - n100 - n010 + n110, k5 = n000 - n010 - n001 + n011;
  const double k6 = n000 - n100 - n001 + n101;
  const double k7 = -n000 + n100 + n010 - n110 + n001 - n101 - n011 + n111;

  // The same interpolation applied to the corner gradients gives Σ_c w_c g_c.
  Vec3 wg;
  for (int a = 0; a < 3; ++a) {
    const double c0 = g000[a], c1 = g100[a] - g000[a], c2 = g010[a] - g000[a], c3 = g001[a] - g000[a];
    const double c4 = g000[a] - g100[a] - g010[a] + g110[a];
    const double c5 = g000[a] - g010[a] - g001[a] + g011[a];
    const double c6 = g000[a] - g100[a] - g001[a] + g101[a];
    const double c7 = -g000[a] + g100[a] + g010[a] - g110[a] + g001[a] - g101[a] - g011[a] + g111[a];
    wg[a] = c0 + c1 * u + c2 * v + c3 * w + c4 * u * v + c5 * v * w + c6 * w * u + c7 * u * v * w;
  }
  gradient = kNormalize * (wg + Vec3(du * (k1 + k4 * v + k6 * w + k7 * v * w), dv * (k2 + k4 * u + k5 * w + k7 * u * w),
                       dw * (k3 + k5 * v + k6 * u + k7 * u * v)));
  // The value by nested lerps, bit for bit the same as value(p).
  return kNormalize * lerp(w, lerp(v, lerp(u, n000, n100), lerp(u, n010, n110)),
                           lerp(v, lerp(u, n001, n101), lerp(u, n011, n111)));
}

double octave_sum_bound(int octaves) { return 2.0 * (1.0 - std::ldexp(1.0, -octaves)); }

double fbm(const PerlinNoise& noise, const Vec3& p, int octaves) {
  double sum = 0.0, scale = 1.0;
  for (int i = 0; i < octaves; ++i, scale *= 2.0) sum += noise.value(scale * p) / scale;
  return sum;
}

double fbm(const PerlinNoise& noise, const Vec3& p, int octaves, Vec3& gradient) {
  double sum = 0.0, scale = 1.0;
  gradient = Vec3(0.0);
  for (int i = 0; i < octaves; ++i, scale *= 2.0) {
    Vec3 g;
    sum += noise.value(scale * p, g) / scale;
    gradient += g;  // d/dp noise(2ⁱp)/2ⁱ = ∇noise(2ⁱp)
  }
  return sum;
}

double turbulence(const PerlinNoise& noise, const Vec3& p, int octaves) {
  double sum = 0.0, scale = 1.0;
  for (int i = 0; i < octaves; ++i, scale *= 2.0) sum += std::abs(noise.value(scale * p)) / scale;
  return sum;
}

double turbulence(const PerlinNoise& noise, const Vec3& p, int octaves, Vec3& gradient) {
  double sum = 0.0, scale = 1.0;
  gradient = Vec3(0.0);
  for (int i = 0; i < octaves; ++i, scale *= 2.0) {
    Vec3 g;
    const double n = noise.value(scale * p, g);
    sum += std::abs(n) / scale;
    if (n < 0.0) g = -g;
    gradient += g;
  }
  return sum;
}

}  // namespace isomesh
