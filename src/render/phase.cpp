#include "isomesh/render/phase.h"

#include "isomesh/core/error.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace isomesh {
namespace {

constexpr double pi = std::numbers::pi;

// Normalisation of the Mie approximations (Nishita et al.), p(μ) = c(1 + k·((1 + μ)/2)^n).
// Over the sphere dω = 2π dμ, and with u = (1 + μ)/2, ∫_{-1}^{1} ((1 + μ)/2)^n dμ = 2/(n + 1), so
//   ∫ (1 + k·u^n) dω = 2π(2 + 2k/(n + 1)).
// Hazy (k 9, n 8):   2π(2 + 2) = 8π,                  c = 1/(8π).
// Murky (k 50, n 32): 2π(2 + 100/33) = 332π/33,       c = 33/(332π).
constexpr double hazy_norm = 1.0 / (8.0 * pi);
constexpr double murky_norm = 33.0 / (332.0 * pi);

// Mean cosine of c(1 + k·u^n): ∫ μ dω = 0 for the constant, and with μ = 2u − 1,
// ∫_{-1}^{1} μ u^n dμ = 2∫_0^1 (2u − 1)u^n du = 2(2/(n + 2) − 1/(n + 1)).
double mie_mean_cosine(double c, double k, int n) {
  return c * 2.0 * pi * k * 2.0 * (2.0 / (n + 2) - 1.0 / (n + 1));
}

const char* const valid_names = "isotropic, rayleigh, mie-hazy, mie-murky, hg:G, cornette-shanks:G (G in (-1, 1))";

}  // namespace

PhaseFunction::PhaseFunction(Kind kind, double g) : kind_(kind), g_(g) {
  if (!(g > -1.0 && g < 1.0)) throw std::invalid_argument("PhaseFunction: g must lie in (-1, 1)");
}

double PhaseFunction::operator()(double mu) const {
  switch (kind_) {
    case Kind::isotropic: return 1.0 / (4.0 * pi);
    case Kind::rayleigh: return 3.0 / (16.0 * pi) * (1.0 + mu * mu);
    case Kind::mie_hazy: return hazy_norm * (1.0 + 9.0 * std::pow(0.5 * (1.0 + mu), 8));
    case Kind::mie_murky: return murky_norm * (1.0 + 50.0 * std::pow(0.5 * (1.0 + mu), 32));
    case Kind::henyey_greenstein: {
      const double d = 1.0 + g_ * g_ - 2.0 * g_ * mu;
      return (1.0 - g_ * g_) / (4.0 * pi * d * std::sqrt(d));
    }
    case Kind::cornette_shanks: {
      const double d = 1.0 + g_ * g_ - 2.0 * g_ * mu;
      return 3.0 / (8.0 * pi) * (1.0 - g_ * g_) * (1.0 + mu * mu) / ((2.0 + g_ * g_) * d * std::sqrt(d));
    }
  }
  return 0.0;
}

double PhaseFunction::mean_cosine() const {
  switch (kind_) {
    case Kind::isotropic:
    case Kind::rayleigh: return 0.0;
    case Kind::mie_hazy: return mie_mean_cosine(hazy_norm, 9.0, 8);
    case Kind::mie_murky: return mie_mean_cosine(murky_norm, 50.0, 32);
    case Kind::henyey_greenstein: return g_;
    case Kind::cornette_shanks: return 3.0 * g_ * (4.0 + g_ * g_) / (5.0 * (2.0 + g_ * g_));
  }
  return 0.0;
}

std::string PhaseFunction::name() const {
  auto with_g = [this](const char* base) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, g_);
    return std::string(base) + ":" + std::string(buf, ec == std::errc() ? end : buf);
  };
  switch (kind_) {
    case Kind::isotropic: return "isotropic";
    case Kind::rayleigh: return "rayleigh";
    case Kind::mie_hazy: return "mie-hazy";
    case Kind::mie_murky: return "mie-murky";
    case Kind::henyey_greenstein: return with_g("hg");
    case Kind::cornette_shanks: return with_g("cornette-shanks");
  }
  return "?";
}

std::vector<std::string> phase_names() {
  return {"isotropic", "rayleigh", "mie-hazy", "mie-murky", "hg", "cornette-shanks"};
}

namespace {

[[noreturn]] void phase_error(const std::string& text, const std::string& problem) { throw ParameterError("phase", text, problem); }

}  // namespace

PhaseFunction parse_phase(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const bool has_g = colon != std::string::npos;
  const std::string g_text = has_g ? text.substr(colon + 1) : std::string();

  PhaseFunction::Kind kind;
  bool takes_g = false;
  if (name == "isotropic") kind = PhaseFunction::Kind::isotropic;
  else if (name == "rayleigh") kind = PhaseFunction::Kind::rayleigh;
  else if (name == "mie-hazy") kind = PhaseFunction::Kind::mie_hazy;
  else if (name == "mie-murky") kind = PhaseFunction::Kind::mie_murky;
  else if (name == "hg" || name == "henyey-greenstein") kind = PhaseFunction::Kind::henyey_greenstein, takes_g = true;
  else if (name == "cornette-shanks") kind = PhaseFunction::Kind::cornette_shanks, takes_g = true;
  else phase_error(text, "unknown phase function '" + name + "' (valid: " + valid_names + ")");

  if (!has_g) return PhaseFunction(kind);
  if (!takes_g) phase_error(text, name + " takes no parameter");
  double g = 0.0;
  const auto [end, ec] = std::from_chars(g_text.data(), g_text.data() + g_text.size(), g);
  if (g_text.empty() || ec != std::errc() || end != g_text.data() + g_text.size())
    phase_error(text, "g must be a number in (-1, 1), got '" + g_text + "'");
  if (!(g > -1.0 && g < 1.0)) phase_error(text, "g must lie in (-1, 1), got " + g_text);
  return PhaseFunction(kind, g);
}

}  // namespace isomesh
