#include "render/pipelines.h"

#include <array>
#include <vector>

#include "core/error.h"
#include "render/gpu_types.h"
#include "render/mesh.h"
#include "render/pipeline_builder.h"
#include "shaders/floor_frag.h"
#include "shaders/floor_vert.h"
#include "shaders/mesh_frag.h"
#include "shaders/mesh_vert.h"
#include "shaders/overlay_frag.h"
#include "shaders/overlay_vert.h"
#include "shaders/shadow_vert.h"

namespace shaker::render {

PipelineFormats choose_formats(const GpuContext& gpu) {
  PipelineFormats f;
  f.depth = gpu.first_supported({VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT,
                                 VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D16_UNORM},
                                VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT);
  if (f.depth == VK_FORMAT_UNDEFINED) throw Error("the Vulkan device offers no depth format");
  // The shadow map is sampled with comparison and linear filtering (2x2 PCF per tap).
  f.shadow = gpu.first_supported({VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM},
                                 VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                     VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                     VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
  if (f.shadow == VK_FORMAT_UNDEFINED) {
    f.shadow = gpu.first_supported(
        {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM},
        VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);
  }
  if (f.shadow == VK_FORMAT_UNDEFINED) throw Error("the Vulkan device cannot sample a depth image");
  const VkPhysicalDeviceLimits& l = gpu.properties().limits;
  const VkSampleCountFlags both = l.framebufferColorSampleCounts & l.framebufferDepthSampleCounts;
  f.samples = (both & VK_SAMPLE_COUNT_4_BIT) ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
  return f;
}

Pipelines::Pipelines(const GpuContext& gpu, const PipelineFormats& formats,
                     const Lighting& lighting)
    : gpu_(gpu), formats_(formats), lighting_(lighting) {
  create_passes();
  create_layout();
  create_pipelines();
}

Pipelines::~Pipelines() {
  VkDevice d = gpu_.device();
  for (VkPipeline p : {mesh_, shadow_, floor_, floor_plain_, overlay_}) {
    if (p) vkDestroyPipeline(d, p, nullptr);
  }
  if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
  if (set_layout_) vkDestroyDescriptorSetLayout(d, set_layout_, nullptr);
  if (main_pass_) vkDestroyRenderPass(d, main_pass_, nullptr);
  if (shadow_pass_) vkDestroyRenderPass(d, shadow_pass_, nullptr);
}

void Pipelines::create_passes() {
  const bool msaa = formats_.samples != VK_SAMPLE_COUNT_1_BIT;
  std::vector<VkAttachmentDescription> att(msaa ? 3 : 2);
  att[0].format = formats_.colour;
  att[0].samples = formats_.samples;
  att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att[0].storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  att[0].finalLayout =
      msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  att[1] = att[0];
  att[1].format = formats_.depth;
  att[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  if (msaa) {
    att[2] = att[0];
    att[2].samples = VK_SAMPLE_COUNT_1_BIT;
    att[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[2].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  }
  const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference resolve{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &colour;
  sub.pResolveAttachments = msaa ? &resolve : nullptr;
  sub.pDepthStencilAttachment = &depth;
  std::array<VkSubpassDependency, 2> dep{};
  // The previous frame's transfer reads of the output and depth writes finish first.
  dep[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dep[0].dstSubpass = 0;
  dep[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep[0].srcAccessMask =
      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep[0].dstStageMask = VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                        VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep[0].dstAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                         VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                         VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  // The resolved image is then copied (readback) or blitted (window).
  dep[1].srcSubpass = 0;
  dep[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dep[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  info.attachmentCount = uint32_t(att.size());
  info.pAttachments = att.data();
  info.subpassCount = 1;
  info.pSubpasses = &sub;
  info.dependencyCount = uint32_t(dep.size());
  info.pDependencies = dep.data();
  vk_check(vkCreateRenderPass(gpu_.device(), &info, nullptr, &main_pass_), "vkCreateRenderPass");

  VkAttachmentDescription sh{};
  sh.format = formats_.shadow;
  sh.samples = VK_SAMPLE_COUNT_1_BIT;
  sh.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  sh.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  sh.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  sh.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  sh.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  sh.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
  VkSubpassDescription ssub{};
  ssub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  const VkAttachmentReference sdepth{0, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  ssub.pDepthStencilAttachment = &sdepth;
  std::array<VkSubpassDependency, 2> sdep{};
  // The previous frame's shadow lookups finish before the map is overwritten.
  sdep[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  sdep[0].dstSubpass = 0;
  sdep[0].srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  sdep[0].srcAccessMask = 0;
  sdep[0].dstStageMask =
      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  sdep[0].dstAccessMask =
      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  sdep[1].srcSubpass = 0;
  sdep[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  sdep[1].srcStageMask = VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  sdep[1].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  sdep[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  sdep[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  VkRenderPassCreateInfo sinfo{};
  sinfo.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  sinfo.attachmentCount = 1;
  sinfo.pAttachments = &sh;
  sinfo.subpassCount = 1;
  sinfo.pSubpasses = &ssub;
  sinfo.dependencyCount = uint32_t(sdep.size());
  sinfo.pDependencies = sdep.data();
  vk_check(vkCreateRenderPass(gpu_.device(), &sinfo, nullptr, &shadow_pass_), "vkCreateRenderPass");
}

void Pipelines::create_layout() {
  std::array<VkDescriptorSetLayoutBinding, 3> b{};
  b[0].binding = 0;
  b[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  b[0].descriptorCount = 1;
  b[0].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  for (int i = 1; i <= 2; ++i) {
    b[i].binding = uint32_t(i);
    b[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    b[i].descriptorCount = 1;
    b[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
  }
  VkDescriptorSetLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  info.bindingCount = uint32_t(b.size());
  info.pBindings = b.data();
  vk_check(vkCreateDescriptorSetLayout(gpu_.device(), &info, nullptr, &set_layout_),
           "vkCreateDescriptorSetLayout");
  VkPipelineLayoutCreateInfo pl{};
  pl.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  pl.setLayoutCount = 1;
  pl.pSetLayouts = &set_layout_;
  vk_check(vkCreatePipelineLayout(gpu_.device(), &pl, nullptr, &layout_), "vkCreatePipelineLayout");
}

void Pipelines::create_pipelines() {
  VkDevice d = gpu_.device();
  const VkShaderModule mesh_v = make_module(d, kSpirv_mesh_vert);
  const VkShaderModule mesh_f = make_module(d, kSpirv_mesh_frag);
  const VkShaderModule shadow_v = make_module(d, kSpirv_shadow_vert);
  const VkShaderModule floor_v = make_module(d, kSpirv_floor_vert);
  const VkShaderModule floor_f = make_module(d, kSpirv_floor_frag);
  const VkShaderModule text_v = make_module(d, kSpirv_overlay_vert);
  const VkShaderModule text_f = make_module(d, kSpirv_overlay_frag);
  // The fragment shaders' specialisation constants (shaders/globals.glsl): the lighting, then
  // whether the floor takes the shadow lookup, then the light's weight.
  struct {
    float ambient, light[3], sky[3];
    VkBool32 floor_shadowed;
    float diffuse;
  } constants{lighting_.ambient,
              {lighting_.light_dir.x, lighting_.light_dir.y, lighting_.light_dir.z},
              {lighting_.sky.r, lighting_.sky.g, lighting_.sky.b},
              VK_TRUE,
              lighting_.diffuse};
  std::array<VkSpecializationMapEntry, 9> entries{};
  for (uint32_t i = 0; i < entries.size(); ++i) entries[i] = {i, 4 * i, 4};
  VkSpecializationInfo spec{};
  spec.mapEntryCount = uint32_t(entries.size());
  spec.pMapEntries = entries.data();
  spec.dataSize = sizeof constants;
  spec.pData = &constants;

  const ShapeInputs in = shape_inputs();

  PipelineDesc mesh;
  mesh.stages = {stage(VK_SHADER_STAGE_VERTEX_BIT, mesh_v),
                 stage(VK_SHADER_STAGE_FRAGMENT_BIT, mesh_f)};
  mesh.stages[1].pSpecializationInfo = &spec;
  mesh.bindings = {in.vertex, in.instance};
  mesh.attributes = {in.position, in.normal, in.rows[0], in.rows[1], in.rows[2], in.colour};
  mesh.cull = VK_CULL_MODE_BACK_BIT;
  mesh.samples = formats_.samples;
  mesh.pass = main_pass_;
  mesh_ = make_pipeline(d, layout_, mesh);

  PipelineDesc shadow;
  shadow.stages = {stage(VK_SHADER_STAGE_VERTEX_BIT, shadow_v)};
  shadow.bindings = {in.vertex, in.instance};
  shadow.attributes = {in.position, in.rows[0], in.rows[1], in.rows[2]};
  shadow.depth_bias = true;
  // The light's projection keeps y up, so CULL_BACK here drops the faces turned towards the
  // light: half the shadow pass's rasterising, and the map stores the casters' far sides, which
  // lit surfaces cannot self-shadow against (the faces it leaves exposed are dark by N.L).
  shadow.cull = VK_CULL_MODE_BACK_BIT;
  shadow.colour = false;
  shadow.pass = shadow_pass_;
  shadow_ = make_pipeline(d, layout_, shadow);

  PipelineDesc floor;
  floor.stages = {stage(VK_SHADER_STAGE_VERTEX_BIT, floor_v),
                  stage(VK_SHADER_STAGE_FRAGMENT_BIT, floor_f)};
  floor.samples = formats_.samples;
  floor.pass = main_pass_;
  // Drawn first, without depth test or write: the shapes drawn over it test against the
  // cleared depth, and the floor, most of the image, costs no per-sample depth traffic.
  floor.depth_test = false;
  floor.stages[1].pSpecializationInfo = &spec;
  floor_ = make_pipeline(d, layout_, floor);
  constants.floor_shadowed = VK_FALSE;
  floor_plain_ = make_pipeline(d, layout_, floor);

  PipelineDesc text;
  text.stages = {stage(VK_SHADER_STAGE_VERTEX_BIT, text_v),
                 stage(VK_SHADER_STAGE_FRAGMENT_BIT, text_f)};
  text.bindings = {{0, sizeof(GpuGlyph), VK_VERTEX_INPUT_RATE_INSTANCE}};
  text.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                     {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16}};
  text.depth_test = false;
  text.samples = formats_.samples;
  text.pass = main_pass_;
  overlay_ = make_pipeline(d, layout_, text);

  for (VkShaderModule m : {mesh_v, mesh_f, shadow_v, floor_v, floor_f, text_v, text_f}) {
    vkDestroyShaderModule(d, m, nullptr);
  }
}

}  // namespace shaker::render
