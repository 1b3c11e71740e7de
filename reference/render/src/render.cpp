// shadeproof::reference::render (reference_renderer.hpp): chooses the visibility and the
// scalar, runs the pass, certifies on request and fills the log.
#include "shadeproof/render/reference_renderer.hpp"

#include "certify.hpp"
#include "job.hpp"

#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/model/errors.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

namespace shadeproof::reference {
namespace {

model::Image render_with_bits(int bits, const model::Scene& scene, const Job& job,
                              JobCounts& counts) {
  return formulas::with_precision(bits, [&]<class S>() { return render_at<S>(scene, job, counts); });
}

model::Visibility choose_visibility(const model::Scene& scene, VisibilityRequest request) {
  const bool needs = model::needs_raycast(scene);
  switch (request) {
    case VisibilityRequest::automatic:
      return needs ? model::Visibility::raycast : model::Visibility::raster;
    case VisibilityRequest::raycast: return model::Visibility::raycast;
    case VisibilityRequest::raster: break;
  }
  if (needs)
    throw model::NotExpressible(
        scene.path + ": raster visibility cannot express " +
        (scene.trace ? std::string("traced reflection and refraction (`trace`)")
                     : std::string("analytic spheres")) +
        "; use raycast visibility");
  return model::Visibility::raster;
}

// Which parts of the lighting equation the scene uses; the others are never computed.
void note_left_out_terms(const model::Scene& scene, std::vector<std::string>& notes) {
  bool specular = false, emission = false, ambient = false, environment = false;
  for (const auto& m : scene.materials) {
    specular |= !m.specular.isZero(0.0) && m.specular_model != model::SpecularModel::none;
    emission |= !m.emission.isZero(0.0);
    ambient |= !m.ambient.isZero(0.0);
    environment |= m.reflect != 0.0 || m.refract != 0.0;
  }
  if (!specular) notes.push_back("specular term left out: no material has Ks and a model");
  if (!emission) notes.push_back("emission left out: every E is 0");
  if (!ambient) notes.push_back("ambient terms left out: every Ka is 0");
  if (!environment) notes.push_back("environment terms left out: every reflect and refract is 0");
  else if (scene.environment.kind == model::EnvironmentKind::none && !scene.trace)
    notes.push_back("environment kind none: env(d) = 0");
  bool attenuated = false;
  for (const auto& l : scene.lights) attenuated |= l.attenuation.form != model::AttenuationForm::none;
  if (!attenuated) notes.push_back("attenuation left out: no light has one (f_att = 1)");
  if (scene.lights.empty()) notes.push_back("no lights: direct terms are E + Ka⊗Ia only");
}

// Raycast visibility shades a hit at its exact 3D barycentrics (docs/conventions.md, "Raycast
// visibility"): an object's `interpolation: "screen"` has no meaning there, and is said so.
void note_raycast_rules(const model::Scene& scene, std::vector<std::string>& notes) {
  std::size_t screen = 0;
  std::string first;
  for (const auto& o : scene.objects) {
    if (o.kind != model::ObjectKind::mesh || o.interpolation != model::Interpolation::screen)
      continue;
    if (screen++ == 0) first = o.name;
  }
  if (screen == 0) return;
  notes.push_back("interpolation \"screen\" is not used in raycast visibility (object '" +
                  first + "'" +
                  (screen > 1 ? " and " + std::to_string(screen - 1) + " more" : std::string()) +
                  "): a ray's hit takes its exact 3D barycentrics, which is perspective-correct "
                  "interpolation");
}

}  // namespace

model::Image render(const model::Scene& scene, const RenderOptions& options, RenderLog* log) {
  const auto start = std::chrono::steady_clock::now();
  if (options.precision_bits < 16)
    throw std::invalid_argument("precision_bits must be at least 16, got " +
                                std::to_string(options.precision_bits));
  model::Scene rounded;
  if (options.inputs_float32) rounded = model::rounded_to_float32(scene);
  const model::Scene& used = options.inputs_float32 ? rounded : scene;

  Job job;
  job.bits = options.precision_bits;
  job.threads = options.threads;
  job.visibility = choose_visibility(used, options.visibility);
  job.progress = options.progress;
  job.progress_to = options.certify ? 0.8 : 1.0;
  JobCounts counts;
  model::Image image = render_with_bits(job.bits, used, job, counts);

  RenderLog out;
  if (options.certify) {
    const std::vector<std::uint8_t> mask = certify_mask(
        image.pixel_count(), static_cast<std::uint64_t>(std::max(options.certify_samples, 0)));
    Job check_job = job;
    check_job.bits = 2 * job.bits;
    check_job.mask = &mask;
    check_job.progress_from = 0.8;
    check_job.progress_to = 1.0;
    JobCounts check_counts;
    const model::Image check = render_with_bits(check_job.bits, used, check_job, check_counts);
    const CertifyResult result = compare_certified(image, check, mask);
    out.certified_pixels = result.pixels;
    out.certify_mismatches = result.mismatches;
    out.certify_min_agreeing_bits = result.min_agreeing_bits;
    out.notes.push_back("certified " + std::to_string(result.pixels) + " pixels against " +
                        std::to_string(check_counts.precision_bits) + " bits: " +
                        std::to_string(result.mismatches) + " differ in float32");
  }
  if (options.progress) options.progress(1.0);

  out.visibility = job.visibility;
  out.scalar = formulas::scalar_name(job.bits);
  out.precision_bits = counts.precision_bits;
  out.triangles = counts.triangles;
  out.zero_area_triangles = counts.zero_area;
  out.culled_triangles = counts.culled;
  out.clipped_triangles = counts.clipped;
  out.dropped_triangles = counts.dropped;
  out.covered_pixels = counts.covered;
  out.nonfinite_pixels = counts.nonfinite;
  out.texture_boundary_pixels = counts.texture_boundary;
  if (counts.texture_boundary > 0)
    out.notes.push_back(std::to_string(counts.texture_boundary) +
                        " pixels shade a checker point within 1e-7 (relative) of a cell "
                        "boundary: another renderer may pick the other cell there");
  note_left_out_terms(used, out.notes);
  if (job.visibility == model::Visibility::raycast) note_raycast_rules(used, out.notes);
  if (options.inputs_float32) out.notes.push_back("inputs rounded to float32 first");
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (log) *log = std::move(out);
  return image;
}

}  // namespace shadeproof::reference
