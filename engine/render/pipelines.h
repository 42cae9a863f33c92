// The render passes and graphics pipelines shared by the headless and windowed paths: a
// depth-only shadow pass from the light, and the main pass (multisampled colour and depth,
// resolved into a single-sampled RGBA8 image) drawing meshes, the floor and the text
// overlay.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "render/gpu_context.h"

namespace shaker::render {

struct PipelineFormats {
  VkFormat colour = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth = VK_FORMAT_UNDEFINED;
  VkFormat shadow = VK_FORMAT_UNDEFINED;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
};

// Chooses formats and the sample count (4x when colour and depth both support it, else 1x)
// from what the device reports; throws when no depth format is usable.
PipelineFormats choose_formats(const GpuContext& gpu);

// The lighting, fixed for the renderer's life and compiled into the fragment shaders as
// specialisation constants (shaders/globals.glsl): the floor's runs for most pixels of the
// image and the meshes' for many small triangles, and on lavapipe every operation on uniforms
// there costs (bench ratio -0.02 for each shader).
struct Lighting {
  float ambient = 0.0f;                   // the light in shadow
  glm::vec3 light_dir{0.0f, 1.0f, 0.0f};  // unit vector towards the directional light
  float diffuse = 1.0f;                   // the directional light's weight where lit
  glm::vec3 sky{0.0f};                    // the colour the floor fades into
};

class Pipelines {
 public:
  Pipelines(const GpuContext& gpu, const PipelineFormats& formats, const Lighting& lighting);
  ~Pipelines();
  Pipelines(const Pipelines&) = delete;
  Pipelines& operator=(const Pipelines&) = delete;

  const PipelineFormats& formats() const { return formats_; }
  VkRenderPass main_pass() const { return main_pass_; }
  VkRenderPass shadow_pass() const { return shadow_pass_; }
  VkDescriptorSetLayout set_layout() const { return set_layout_; }
  VkPipelineLayout layout() const { return layout_; }
  VkPipeline mesh() const { return mesh_; }
  VkPipeline shadow() const { return shadow_; }
  // The floor's middle cell with the shadow lookup, and the cells around it without.
  VkPipeline floor() const { return floor_; }
  VkPipeline floor_unshadowed() const { return floor_plain_; }
  VkPipeline overlay() const { return overlay_; }

 private:
  void create_passes();
  void create_layout();
  void create_pipelines();

  const GpuContext& gpu_;
  PipelineFormats formats_;
  Lighting lighting_;
  VkRenderPass main_pass_ = VK_NULL_HANDLE;
  VkRenderPass shadow_pass_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline mesh_ = VK_NULL_HANDLE;
  VkPipeline shadow_ = VK_NULL_HANDLE;
  VkPipeline floor_ = VK_NULL_HANDLE;
  VkPipeline floor_plain_ = VK_NULL_HANDLE;
  VkPipeline overlay_ = VK_NULL_HANDLE;
};

}  // namespace shaker::render
