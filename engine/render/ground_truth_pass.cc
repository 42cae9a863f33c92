#include "render/ground_truth_pass.h"

#include <array>
#include <cstring>

#include "core/error.h"
#include "render/pipeline_builder.h"
#include "shaders/ground_truth_floor_vert.h"
#include "shaders/ground_truth_frag.h"
#include "shaders/ground_truth_vert.h"

namespace shaker::render {

namespace {

constexpr VkFormat kTruthFormat = VK_FORMAT_R16G16_UINT;  // r: depth in mm, g: segment id

}  // namespace

GroundTruthPass::GroundTruthPass(const GpuContext& gpu, VkFormat depth_format,
                                 VkPipelineLayout layout, int width, int height)
    : gpu_(gpu), width_(width), height_(height) {
  create_pass(depth_format);
  create_pipelines(layout);
  const uint32_t w = uint32_t(width), h = uint32_t(height);
  target_ = gpu.create_image(w, h, kTruthFormat, VK_SAMPLE_COUNT_1_BIT,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT);
  depth_ = gpu.create_image(
      w, h, depth_format, VK_SAMPLE_COUNT_1_BIT,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
      VK_IMAGE_ASPECT_DEPTH_BIT);
  const VkImageView views[] = {target_.view, depth_.view};
  VkFramebufferCreateInfo fb{};
  fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fb.renderPass = pass_;
  fb.attachmentCount = 2;
  fb.pAttachments = views;
  fb.width = w;
  fb.height = h;
  fb.layers = 1;
  vk_check(vkCreateFramebuffer(gpu.device(), &fb, nullptr, &framebuffer_), "vkCreateFramebuffer");
  readback_ = gpu.create_buffer(VkDeviceSize(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

GroundTruthPass::~GroundTruthPass() {
  VkDevice d = gpu_.device();
  if (framebuffer_) vkDestroyFramebuffer(d, framebuffer_, nullptr);
  gpu_.destroy(target_);
  gpu_.destroy(depth_);
  gpu_.destroy(readback_);
  for (VkPipeline p : {floor_, shapes_[0], shapes_[1], shapes_[2]}) {
    if (p) vkDestroyPipeline(d, p, nullptr);
  }
  if (pass_) vkDestroyRenderPass(d, pass_, nullptr);
}

void GroundTruthPass::create_pass(VkFormat depth_format) {
  std::array<VkAttachmentDescription, 2> att{};
  att[0].format = kTruthFormat;
  att[0].samples = VK_SAMPLE_COUNT_1_BIT;
  att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  att[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  att[1] = att[0];
  att[1].format = depth_format;
  att[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &colour;
  sub.pDepthStencilAttachment = &depth;
  std::array<VkSubpassDependency, 2> dep{};
  // As the colour pass: the previous frame's copy of the target and depth writes finish first,
  // and the copy of this frame's target waits for the pass.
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
  vk_check(vkCreateRenderPass(gpu_.device(), &info, nullptr, &pass_), "vkCreateRenderPass");
}

void GroundTruthPass::create_pipelines(VkPipelineLayout layout) {
  VkDevice d = gpu_.device();
  const VkShaderModule shape_v = make_module(d, kSpirv_ground_truth_vert);
  const VkShaderModule floor_v = make_module(d, kSpirv_ground_truth_floor_vert);
  const VkShaderModule frag = make_module(d, kSpirv_ground_truth_frag);
  // One constant per pipeline, each with its own storage.
  const int32_t surfaces[3] = {0, 1, 2};
  const VkSpecializationMapEntry entry{0, 0, sizeof(int32_t)};
  VkSpecializationInfo spec[3] = {};
  for (int i = 0; i < 3; ++i) spec[i] = {1, &entry, sizeof(int32_t), &surfaces[i]};

  // The floor first, without depth test or write, as in the colour pass: shapes drawn after it
  // cover it wherever they are drawn in the colour image.
  PipelineDesc floor;
  floor.stages = {stage(VK_SHADER_STAGE_VERTEX_BIT, floor_v),
                  stage(VK_SHADER_STAGE_FRAGMENT_BIT, frag)};
  floor.stages[1].pSpecializationInfo = &spec[0];
  floor.depth_test = false;
  floor.pass = pass_;
  floor_ = make_pipeline(d, layout, floor);

  const ShapeInputs in = shape_inputs();
  PipelineDesc shape;
  shape.stages = {stage(VK_SHADER_STAGE_VERTEX_BIT, shape_v),
                  stage(VK_SHADER_STAGE_FRAGMENT_BIT, frag)};
  shape.bindings = {in.vertex, in.instance};
  shape.attributes = {in.position, in.rows[0], in.rows[1], in.rows[2], in.colour};
  shape.cull = VK_CULL_MODE_BACK_BIT;
  shape.pass = pass_;
  for (int i = 0; i < 3; ++i) {
    shape.stages[1].pSpecializationInfo = &spec[i];
    shapes_[i] = make_pipeline(d, layout, shape);
  }
  for (VkShaderModule m : {shape_v, floor_v, frag}) vkDestroyShaderModule(d, m, nullptr);
}

void GroundTruthPass::begin(VkCommandBuffer cmd) const {
  const uint32_t w = uint32_t(width_), h = uint32_t(height_);
  std::array<VkClearValue, 2> clear{};
  clear[0].color.uint32[0] = clear[0].color.uint32[1] = 0;
  clear[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  begin.renderPass = pass_;
  begin.framebuffer = framebuffer_;
  begin.renderArea = {{0, 0}, {w, h}};
  begin.clearValueCount = 2;
  begin.pClearValues = clear.data();
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  const VkViewport vp{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
  const VkRect2D sc{{0, 0}, {w, h}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
}

void GroundTruthPass::end(VkCommandBuffer cmd) const {
  vkCmdEndRenderPass(cmd);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {uint32_t(width_), uint32_t(height_), 1};
  vkCmdCopyImageToBuffer(cmd, target_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer,
                         1, &copy);
}

GroundTruth GroundTruthPass::read() const {
  GroundTruth t;
  t.width = width_;
  t.height = height_;
  const size_t n = size_t(width_) * height_;
  t.depth_mm.resize(n);
  t.segment.resize(n);
  const uint16_t* texel = static_cast<const uint16_t*>(readback_.mapped);
  for (size_t i = 0; i < n; ++i) {
    t.depth_mm[i] = texel[2 * i];
    t.segment[i] = texel[2 * i + 1];
  }
  return t;
}

}  // namespace shaker::render
