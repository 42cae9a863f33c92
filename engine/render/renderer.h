// The renderer: draws a DrawList through a Camera into an image of a fixed size. Headless,
// render() records the frame, copies the result to host memory and returns it; the window
// records the same frame with record() and blits output_image() to its swapchain, so both paths
// share every pipeline and every command of the frame.
//
// One frame is in flight at a time (CPU-side instance data is rewritten per frame), which is
// also what keeps the output deterministic.
#pragma once

#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gpu_context.h"
#include "render/ground_truth.h"
#include "render/ground_truth_pass.h"
#include "render/image.h"
#include "render/instances.h"
#include "render/pipelines.h"

namespace shaker::render {

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int shadow_map_size = 512;  // texels per side (the light's view is fitted to the casters)
  // The directional light: towards it (any length; normalised; at least 6 degrees above the
  // horizon, so shadows fall on the floor) and its strength (0..10, 1 the default look).
  Vec3 light = light_direction();
  double light_intensity = 1.0;
};

// The resources of the renderer that do not change per frame (meshes, font, shadow map,
// samplers, descriptors) and those that depend on the image size.
struct RenderResources;

class Renderer {
 public:
  // Validates the settings (sizes 16..8192, shadow map 256..8192, the light as above).
  Renderer(GpuContext& gpu, const RenderSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return settings_.width; }
  int height() const { return settings_.height; }
  const RenderSettings& settings() const { return settings_; }
  const PipelineFormats& formats() const { return pipelines_->formats(); }
  GpuContext& gpu() { return gpu_; }

  // Changes the image size (the window's resize); waits for the device first.
  void resize(int width, int height);

  // Headless: validates the list, draws it and reads the image back.
  Image render(const DrawList& list, const Camera& camera);
  Image render(const DrawList& list, const CameraView& view);
  // The same image, and the frame's ground truth from the ground-truth pass (ground_truth_pass.h)
  // recorded after the colour pass in the same submission.
  Image render(const DrawList& list, const CameraView& view, GroundTruth& truth);

  // The shared frame: prepare() writes the frame's data into host-visible buffers (the previous
  // frame must have finished), record() appends the shadow and main passes to `cmd`. After it,
  // output_image() holds the frame in TRANSFER_SRC_OPTIMAL layout.
  void prepare(const DrawList& list, const CameraView& view);
  void record(VkCommandBuffer cmd) const;
  VkImage output_image() const;

  // Triangles drawn in the last prepared frame (shadow pass included): a figure for benchmarks.
  long long triangles() const { return triangles_; }

 private:
  void upload_static();
  void create_size_dependent();
  void destroy_size_dependent();
  void ensure_capacity(size_t instances, size_t glyphs);
  void record_ground_truth(VkCommandBuffer cmd);
  Image submit(const DrawList& list, const CameraView& view, GroundTruth* truth);

  GpuContext& gpu_;
  RenderSettings settings_;
  Vec3 light_;  // settings_.light normalised
  std::unique_ptr<Pipelines> pipelines_;
  std::unique_ptr<RenderResources> res_;
  std::unique_ptr<GroundTruthPass> truth_;  // made by the first frame that asks for it
  // What record() draws, from the last prepare(): instanced draws of the shapes (mesh index as
  // in RenderResources::meshes) for the main and the shadow pass.
  struct ShapeDraw {
    int mesh;
    uint32_t first_instance, count;
  };
  std::vector<ShapeDraw> main_draws_, shadow_draws_;
  size_t glyph_count_ = 0;
  bool draw_floor_ = false, draw_shadows_ = false;
  long long triangles_ = 0;
};

}  // namespace shaker::render
