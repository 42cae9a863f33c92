// What every graphics pipeline of the renderer is built from (the colour passes of pipelines.h
// and the ground-truth pass): shader modules from embedded SPIR-V, a description of the fixed
// functions, and the pipeline made from it (viewport and scissor dynamic).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shaker::render {

VkShaderModule make_module(VkDevice device, const uint32_t* code, size_t words);
template <size_t N>
VkShaderModule make_module(VkDevice device, const uint32_t (&code)[N]) {
  return make_module(device, code, N);
}

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits s, VkShaderModule m);

struct PipelineDesc {
  std::vector<VkPipelineShaderStageCreateInfo> stages;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool depth_test = true;
  bool depth_write = true;
  bool depth_bias = false;
  bool colour = true;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkRenderPass pass = VK_NULL_HANDLE;
};

VkPipeline make_pipeline(VkDevice device, VkPipelineLayout layout, const PipelineDesc& d);

// The vertex inputs of the instanced shapes (mesh.vert, shadow.vert, ground_truth.vert):
// binding 0 the unit mesh's vertices, binding 1 one GpuInstance per shape.
struct ShapeInputs {
  VkVertexInputBindingDescription vertex, instance;
  VkVertexInputAttributeDescription position, normal, rows[3], colour;
};
ShapeInputs shape_inputs();

}  // namespace shaker::render
