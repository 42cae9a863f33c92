// The ground-truth pass (issue 18): after the colour pass, the same instances (same meshes, same
// levels of detail) and the floor drawn once more, single-sampled, into an R16G16_UINT target of
// depth in millimetres and segment id (shaders/ground_truth.frag), with a depth buffer of its
// own, then copied to host memory. Built by the renderer the first time a frame asks for ground
// truth, so frames without it cost nothing more.
#pragma once

#include <vulkan/vulkan.h>

#include "render/gpu_context.h"
#include "render/ground_truth.h"

namespace shaker::render {

// How the fragment shader finds the depth of a shape (shaders/ground_truth.frag's kSurface).
enum class TruthSurface { kPlanar = 0, kEllipsoid = 1, kCylinder = 2 };

class GroundTruthPass {
 public:
  // `layout` is the colour pipelines' layout (the same descriptor set: the per-frame globals).
  GroundTruthPass(const GpuContext& gpu, VkFormat depth_format, VkPipelineLayout layout, int width,
                  int height);
  ~GroundTruthPass();
  GroundTruthPass(const GroundTruthPass&) = delete;
  GroundTruthPass& operator=(const GroundTruthPass&) = delete;

  // Begins the pass (target cleared to 0, depth to 1) with the viewport of the whole image.
  void begin(VkCommandBuffer cmd) const;
  VkPipeline floor() const { return floor_; }
  VkPipeline shape(TruthSurface s) const { return shapes_[int(s)]; }
  // Ends the pass and copies the target into the readback buffer (the caller makes the copy
  // visible to the host before read()).
  void end(VkCommandBuffer cmd) const;
  // The last frame's ground truth, once its submission has finished.
  GroundTruth read() const;

 private:
  void create_pass(VkFormat depth_format);
  void create_pipelines(VkPipelineLayout layout);

  const GpuContext& gpu_;
  int width_, height_;
  VkRenderPass pass_ = VK_NULL_HANDLE;
  VkPipeline floor_ = VK_NULL_HANDLE;
  VkPipeline shapes_[3] = {VK_NULL_HANDLE, VK_NULL_HANDLE, VK_NULL_HANDLE};
  GpuImage target_, depth_;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
  GpuBuffer readback_;
};

}  // namespace shaker::render
