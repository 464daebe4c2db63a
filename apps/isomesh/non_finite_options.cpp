#include "non_finite_options.h"

#include "isomesh/core/error.h"

#include <cmath>
#include <string>

namespace isomesh::cli {
namespace {

const char* to_name(NonFiniteAs as) { return as == NonFiniteAs::inside ? "inside" : "outside"; }
NonFiniteAs from_name(const std::string& s) { return s == "inside" ? NonFiniteAs::inside : NonFiniteAs::outside; }

std::string count_phrase(Index n, const char* what) { return std::to_string(n) + " " + what + " sample" + (n == 1 ? "" : "s"); }

}  // namespace

const char* const non_finite_help =
    "NaN and +-Inf samples: by default the run stops (exit code 2) naming how many there are\n"
    "and where the first is. --nan-as outside|inside goes on: before meshing, each NaN becomes\n"
    "the largest float below the threshold (outside) or the smallest float above it (inside),\n"
    "+Inf becomes the inside value and -Inf the outside value (--inf-as outside|inside puts\n"
    "both on one side; --inf-as alone is enough for a volume with Inf but no NaN). The surface\n"
    "then passes through the replaced samples: they are outside (inside), and no more.";

void add_non_finite_options(CLI::App& cmd, NonFiniteArgs& args) {
  cmd.add_option("--nan-as", args.nan_as,
                 "Go on despite NaN/Inf samples: treat NaN as outside or inside the surface (see below)")
      ->check(CLI::IsMember({"outside", "inside"}));
  cmd.add_option("--inf-as", args.inf_as,
                 "How +-Inf samples count: sign (+Inf inside, -Inf outside; the default with --nan-as), outside or inside")
      ->check(CLI::IsMember({"sign", "outside", "inside"}));
}

NonFinitePlan plan_non_finite(const std::string& input, const DenseVolume& volume, const ValueRange& range, const NonFiniteArgs& args) {
  NonFinitePlan plan;
  if (range.nan_count == 0 && range.inf_count == 0) return plan;
  plan.found = find_non_finite(volume);
  const NonFiniteSamples& f = plan.found;
  if (!f.any()) return plan;

  const bool nan_ok = f.nan == 0 || !args.nan_as.empty();
  const bool inf_ok = f.inf() == 0 || !args.nan_as.empty() || !args.inf_as.empty();
  if (!nan_ok || !inf_ok) {
    const GridGeometry& g = volume.geometry();
    const Index nx = g.nx(), ny = g.ny();
    const Index i = f.first % nx, j = (f.first / nx) % ny, k = f.first / (nx * ny);
    const float v = volume.data()[f.first];
    const Vec3 p = g.world(double(i), double(j), double(k));
    const std::string what = std::isnan(v) ? "NaN" : v > 0.0f ? "+Inf" : "-Inf";
    std::string msg = input + ": " + count_phrase(f.nan, "NaN") + " and " + count_phrase(f.inf(), "Inf") + " (of " +
                      std::to_string(g.sample_count()) + "); the first, " + what + ", at index (" + std::to_string(i) +
                      ", " + std::to_string(j) + ", " + std::to_string(k) + "), world (" + format_number(p.x) + ", " +
                      format_number(p.y) + ", " + format_number(p.z) + "); ";
    if (!args.inf_as.empty())
      msg += "--inf-as covers only Inf samples: pass --nan-as outside or --nan-as inside to mesh anyway";
    else
      msg += "pass --nan-as outside or --nan-as inside to mesh anyway";
    throw InputError(msg);
  }

  NonFiniteRule rule;
  rule.nan = from_name(args.nan_as);
  if (args.inf_as == "outside" || args.inf_as == "inside") rule.pos_inf = rule.neg_inf = from_name(args.inf_as);
  plan.rule = rule;
  return plan;
}

void NonFinitePlan::apply(DenseVolume& volume, double iso) const {
  if (rule) replace_non_finite(volume, iso, *rule);
}

void NonFinitePlan::report(Report& r) const {
  nlohmann::json j = {{"nan", found.nan}, {"pos_inf", found.pos_inf}, {"neg_inf", found.neg_inf}};
  if (!rule) {
    r.add("non_finite", j, "none");
    return;
  }
  std::string display;
  auto part = [&](Index n, const char* what, NonFiniteAs as, const char* key) {
    j[key] = to_name(as);
    if (n == 0) return;
    display += (display.empty() ? "" : ", ") + std::to_string(n) + " " + what + " as " + to_name(as);
  };
  part(found.nan, "NaN", rule->nan, "nan_as");
  part(found.pos_inf, "+Inf", rule->pos_inf, "pos_inf_as");
  part(found.neg_inf, "-Inf", rule->neg_inf, "neg_inf_as");
  display += " (replaced by the nearest float below/above the threshold)";
  r.add("non_finite", j, display);
}

}  // namespace isomesh::cli
