#include "isomesh/render/phase.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace isomesh;

namespace {

// 2π ∫_{-1}^{1} p(μ)·μ^power dμ by composite Simpson on 20000 intervals.
double sphere_integral(const PhaseFunction& p, int power) {
  const int n = 20000;
  const double h = 2.0 / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double mu = -1.0 + i * h;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += w * p(mu) * std::pow(mu, power);
  }
  return 2.0 * std::numbers::pi * s * h / 3.0;
}

std::vector<PhaseFunction> all_phases() {
  std::vector<PhaseFunction> v = {PhaseFunction(PhaseFunction::Kind::isotropic), PhaseFunction(PhaseFunction::Kind::rayleigh),
                                  PhaseFunction(PhaseFunction::Kind::mie_hazy), PhaseFunction(PhaseFunction::Kind::mie_murky)};
  for (double g : {-0.9, -0.5, 0.0, 0.3, 0.6, 0.9}) {
    v.emplace_back(PhaseFunction::Kind::henyey_greenstein, g);
    v.emplace_back(PhaseFunction::Kind::cornette_shanks, g);
  }
  return v;
}

TEST(Phase, EveryFunctionIntegratesToOneOverTheSphere) {
  for (const PhaseFunction& p : all_phases()) EXPECT_NEAR(sphere_integral(p, 0), 1.0, 1e-3) << p.name();
}

TEST(Phase, MeanCosineMatchesTheClosedForm) {
  for (const PhaseFunction& p : all_phases()) EXPECT_NEAR(sphere_integral(p, 1), p.mean_cosine(), 1e-3) << p.name();
  // Henyey–Greenstein's mean cosine is g itself; Cornette–Shanks's is not (it is below g for g > 0).
  EXPECT_NEAR(sphere_integral(PhaseFunction(PhaseFunction::Kind::henyey_greenstein, 0.6), 1), 0.6, 1e-3);
  EXPECT_NEAR(sphere_integral(PhaseFunction(PhaseFunction::Kind::henyey_greenstein, -0.3), 1), -0.3, 1e-3);
  EXPECT_NEAR(PhaseFunction(PhaseFunction::Kind::cornette_shanks, 0.7).mean_cosine(), 3 * 0.7 * (4 + 0.49) / (5 * 2.49), 1e-12);
  // The Mie approximations scatter forward, murky more than hazy.
  const double hazy = PhaseFunction(PhaseFunction::Kind::mie_hazy).mean_cosine();
  const double murky = PhaseFunction(PhaseFunction::Kind::mie_murky).mean_cosine();
  EXPECT_GT(hazy, 0.2);
  EXPECT_GT(murky, hazy);
}

TEST(Phase, KnownValues) {
  const double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(PhaseFunction()(0.3), 1.0 / (4 * pi));
  const PhaseFunction r(PhaseFunction::Kind::rayleigh);
  EXPECT_DOUBLE_EQ(r(1.0), 6.0 / (16 * pi));
  EXPECT_DOUBLE_EQ(r(0.0), 3.0 / (16 * pi));
  for (double mu : {0.1, 0.5, 0.9}) EXPECT_DOUBLE_EQ(r(mu), r(-mu));
  EXPECT_DOUBLE_EQ(PhaseFunction(PhaseFunction::Kind::mie_hazy)(-1.0), 1.0 / (8 * pi));
  EXPECT_DOUBLE_EQ(PhaseFunction(PhaseFunction::Kind::mie_hazy)(1.0), 10.0 / (8 * pi));
  EXPECT_DOUBLE_EQ(PhaseFunction(PhaseFunction::Kind::mie_murky)(1.0), 51.0 * 33.0 / (332 * pi));
  // Henyey–Greenstein forward peak (1 + g)/(4π(1 − g)²); g = 0 is isotropic.
  EXPECT_NEAR(PhaseFunction(PhaseFunction::Kind::henyey_greenstein, 0.5)(1.0), 1.5 / (4 * pi * 0.25), 1e-12);
  EXPECT_NEAR(PhaseFunction(PhaseFunction::Kind::henyey_greenstein, 0.0)(-0.7), 1.0 / (4 * pi), 1e-15);
  // Cornette–Shanks with g = 0 is Rayleigh.
  EXPECT_NEAR(PhaseFunction(PhaseFunction::Kind::cornette_shanks, 0.0)(0.4), r(0.4), 1e-15);
}

TEST(Phase, ParsesNamesAndParameters) {
  EXPECT_EQ(parse_phase("isotropic").kind(), PhaseFunction::Kind::isotropic);
  EXPECT_EQ(parse_phase("rayleigh").kind(), PhaseFunction::Kind::rayleigh);
  EXPECT_EQ(parse_phase("mie-hazy").kind(), PhaseFunction::Kind::mie_hazy);
  EXPECT_EQ(parse_phase("mie-murky").kind(), PhaseFunction::Kind::mie_murky);
  const PhaseFunction hg = parse_phase("hg:0.6");
  EXPECT_EQ(hg.kind(), PhaseFunction::Kind::henyey_greenstein);
  EXPECT_DOUBLE_EQ(hg.g(), 0.6);
  EXPECT_EQ(hg.name(), "hg:0.6");
  EXPECT_DOUBLE_EQ(parse_phase("henyey-greenstein:-0.25").g(), -0.25);
  const PhaseFunction cs = parse_phase("cornette-shanks:0.7");
  EXPECT_EQ(cs.kind(), PhaseFunction::Kind::cornette_shanks);
  EXPECT_DOUBLE_EQ(cs.g(), 0.7);
  EXPECT_DOUBLE_EQ(parse_phase("hg").g(), 0.0);
  for (const std::string s : {"isotropic", "rayleigh", "mie-hazy", "mie-murky", "hg:0.6", "cornette-shanks:-0.5"})
    EXPECT_EQ(parse_phase(s).name(), s);
}

std::string error_of(const std::string& text) {
  try {
    parse_phase(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Phase, BadNamesAndParametersAreOneLineInputErrors) {
  const std::string unknown = error_of("mie");
  EXPECT_NE(unknown.find("unknown phase function 'mie'"), std::string::npos) << unknown;
  for (const char* name : {"isotropic", "rayleigh", "mie-hazy", "mie-murky", "hg:G", "cornette-shanks:G"})
    EXPECT_NE(unknown.find(name), std::string::npos) << unknown;
  for (const char* bad : {"hg:1", "hg:-1", "hg:1.5", "cornette-shanks:-2", "hg:nan"})
    EXPECT_NE(error_of(bad).find("(-1, 1)"), std::string::npos) << bad << ": " << error_of(bad);
  EXPECT_NE(error_of("hg:").find("must be a number"), std::string::npos);
  EXPECT_NE(error_of("hg:0.5x").find("must be a number"), std::string::npos);
  EXPECT_NE(error_of("rayleigh:0.3").find("takes no parameter"), std::string::npos);
  for (const char* bad : {"", "mie", "hg:1", "hg:", "rayleigh:0.3"}) EXPECT_EQ(error_of(bad).find('\n'), std::string::npos);
  EXPECT_THROW(PhaseFunction(PhaseFunction::Kind::henyey_greenstein, 1.0), std::invalid_argument);
}

}  // namespace
