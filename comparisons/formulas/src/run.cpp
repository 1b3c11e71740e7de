// `shadeproof formulas`: the catalogue through every variant.
#include "measure.hpp"
#include "user_variant.hpp"

#if SHADEPROOF_HAVE_FAST
#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/fast/test_hooks.hpp"
#endif

#include <algorithm>
#include <fstream>
#include <thread>

namespace shadeproof::formulas_report {
namespace {

using detail::FormulaDef;
using detail::InputSet;
using detail::Points;

// A variant: its name and how it evaluates a set's points (n × outputs floats, point-major).
struct Variant {
  std::string name;
  std::function<bool(const FormulaDef&)> applies;
  std::function<void(const FormulaDef&, const InputSet&, const Points&, std::vector<float>&)> run;
};

// S = float: the reference formula instantiated at float (the naive baseline). S = double:
// the same at double, each output rounded once to float.
template <class S>
void run_scalar(const FormulaDef& def, const InputSet& set, const Points& pts,
                std::vector<float>& out) {
  const auto ni = static_cast<std::size_t>(def.inputs), no = static_cast<std::size_t>(def.outputs);
  std::vector<S> in(ni), p(set.params.begin(), set.params.end()), o(no);
  const detail::Eval<S> f = [&] {
    if constexpr (std::is_same_v<S, float>) return def.f32; else return def.f64;
  }();
  for (std::size_t i = 0; i < pts.n; ++i) {
    for (std::size_t k = 0; k < ni; ++k) in[k] = S(pts.in[i * ni + k]);
    f(in.data(), p.data(), o.data());
    for (std::size_t k = 0; k < no; ++k) out[i * no + k] = static_cast<float>(o[k]);
  }
}

std::vector<Variant> variants() {
  std::vector<Variant> v;
  auto always = [](const FormulaDef&) { return true; };
  v.push_back({"naive_f32", always, run_scalar<float>});
  v.push_back({"double", always, run_scalar<double>});
#if SHADEPROOF_HAVE_FAST
  // The widest SIMD target this CPU runs, and Highway's scalar fallback.
  std::vector<fast::Target> targets;
  for (const fast::Target t : fast::supported_targets())
    if (t != fast::Target::automatic && t != fast::Target::scalar) {
      targets.push_back(t);
      break;
    }
  const auto all = fast::supported_targets();
  if (std::find(all.begin(), all.end(), fast::Target::scalar) != all.end())
    targets.push_back(fast::Target::scalar);
  for (const fast::Mode mode : {fast::Mode::accurate, fast::Mode::fast})
    for (const fast::Target t : targets) {
      const std::string name = std::string("fast_") +
                               (mode == fast::Mode::accurate ? "accurate" : "fast") + "_" +
                               fast::target_name(t);
      v.push_back({name, [](const FormulaDef& d) { return d.fast.present(); },
                   [t, mode](const FormulaDef& d, const InputSet& s, const Points& p,
                             std::vector<float>& o) {
                     detail::run_fast(static_cast<int>(t), static_cast<int>(mode), d, s, p, o);
                   }});
    }
#endif
  return v;
}

std::string machine() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) +
         " hardware threads, single-threaded measurement";
}

}  // namespace

std::vector<std::string> formula_names() {
  std::vector<std::string> names;
  for (const FormulaDef& d : detail::catalogue()) names.push_back(d.name);
  return names;
}

std::vector<FormulaSignature> formula_signatures() {
  std::vector<FormulaSignature> out;
  for (const FormulaDef& d : detail::catalogue())
    out.push_back({d.name, d.lecture, d.input_doc, d.output_doc, d.inputs, d.outputs});
  return out;
}

Report run(const Options& options) {
  Report report;
  report.options = options;
  report.machine = machine();
  const std::vector<Variant> all = variants();
  for (const Variant& v : all) report.variants.push_back(v.name);
  const auto users = detail::load_user_variants(options, report.variants);
  for (const auto& u : users) {
    report.variants.push_back(u->info.name);
    report.user_variants.push_back(u->info);
  }
  for (const FormulaDef& def : detail::catalogue()) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), def.name) == options.only.end())
      continue;
    FormulaInfo info{def.name, def.lecture, def.input_doc, def.output_doc, {}, false, {}};
    info.fast = std::any_of(all.begin(), all.end(), [&](const Variant& v) {
      return v.name.rfind("fast_", 0) == 0 && v.applies(def);
    });
    for (const detail::NoHook& h : detail::no_hook_reasons())
      if (h.formula == def.name && !info.fast) info.no_fast_hook = h.reason;
    for (const InputSet& set : def.sets) {
      info.sets.push_back(set.name);
      const Points pts = detail::generate(def, set, options);
      const detail::Reference ref = detail::reference(def, set, pts);
      report.reference.push_back(
          {def.name, set.name, ref.min_bits, ref.min_conditioned_bits, ref.levels});
      for (const Variant& v : all) {
        if (!v.applies(def)) continue;
        std::vector<float> got(pts.n * static_cast<std::size_t>(def.outputs), 0.0f);
        v.run(def, set, pts, got);
        std::vector<char> excluded;
        if (v.name.rfind("fast_", 0) == 0 && def.fast.excluded) {
          excluded.resize(pts.n);
          for (std::size_t i = 0; i < pts.n; ++i)
            excluded[i] = def.fast.excluded(pts.in.data() + i * def.inputs, set.params.data());
        }
        Measurement m = detail::compare(def, set, pts, ref, got, excluded);
        m.variant = v.name;
        if (options.timing) {
          std::vector<float> scratch(got.size());
          m.ns_per_eval = detail::time_ns(pts.n, [&] { v.run(def, set, pts, scratch); });
        }
        report.rows.push_back(std::move(m));
      }
      // A user's variant in a child process: a crash or a hang fails its row only.
      for (const auto& u : users) {
        const auto fn = u->functions.find(def.name);
        if (fn == u->functions.end()) continue;
        const detail::UserRun run = detail::run_user_variant(fn->second, def, set, pts,
                                                             options.timing,
                                                             options.user_time_limit);
        Measurement m;
        if (run.failure.empty()) {
          m = detail::compare(def, set, pts, ref, run.out, {});
          m.ns_per_eval = run.ns_per_eval;
        } else {
          m.formula = def.name, m.input_set = set.name, m.points = pts.n;
          m.failure = run.failure;
        }
        m.variant = u->info.name;
        report.rows.push_back(std::move(m));
      }
    }
    report.formulas.push_back(std::move(info));
  }
  return report;
}

}  // namespace shadeproof::formulas_report
