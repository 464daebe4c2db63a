#pragma once
// Phase functions for single scattering: the density p(cos θ) of light
// travelling along one direction being scattered into another at angle θ,
// normalised so that it integrates to 1 over the sphere of directions.
// cos θ = 1 is forward scattering (no change of direction).
#include <string>
#include <vector>

namespace isomesh {

class PhaseFunction {
 public:
  enum class Kind { isotropic, rayleigh, mie_hazy, mie_murky, henyey_greenstein, cornette_shanks };

  PhaseFunction() = default;
  // g is used by Henyey–Greenstein and Cornette–Shanks only; it must lie in
  // (-1, 1) (std::invalid_argument otherwise; parse_phase gives InputErrors).
  explicit PhaseFunction(Kind kind, double g = 0.0);

  double operator()(double cos_theta) const;
  Kind kind() const { return kind_; }
  double g() const { return g_; }
  // The mean cosine ∫ p(μ) μ dω where it has a closed form (0 for the
  // symmetric ones, g for Henyey–Greenstein, 3g(4 + g²)/(5(2 + g²)) for
  // Cornette–Shanks; Mie hazy and murky have one too, see phase.cpp).
  double mean_cosine() const;
  // "hg:0.6" and the like: the form parse_phase reads back.
  std::string name() const;

 private:
  Kind kind_ = Kind::isotropic;
  double g_ = 0.0;
};

// "NAME[:g]": isotropic, rayleigh, mie-hazy, mie-murky, hg:G (henyey-greenstein:G),
// cornette-shanks:G (g defaults to 0 when omitted). Throws InputError with one
// line: an unknown name lists the valid ones; g must be a number in (-1, 1);
// the functions without g take none.
PhaseFunction parse_phase(const std::string& text);
std::vector<std::string> phase_names();

}  // namespace isomesh
