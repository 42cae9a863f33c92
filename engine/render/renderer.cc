#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "render/font.h"
#include "render/mesh.h"
#include "render/shadow_fit.h"
#include "render/sphere_mesh.h"

namespace shaker::render {

namespace {

// Colours of the world (linear values written to the image as is).
constexpr glm::vec4 kSky(0.78f, 0.84f, 0.90f, 1.0f);
constexpr float kAmbient = 0.38f;
// The floor extends about three times the radius of what is drawn around its middle, at least
// 10 m and at most 25 m, fading into the sky: a floor to the horizon would cost lavapipe the
// shading of most of the image for grid lines too fine to see.
constexpr double kFloorMinHalfSize = 10.0, kFloorMaxHalfSize = 25.0;  // metres
constexpr double kGridSpacing = 1.0;                                  // metres

struct MeshRange {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  int32_t vertex_offset = 0;
};

// The light's minimum elevation: sin(6 degrees). Lower, shadows stretch beyond the floor.
constexpr double kMinLightElevation = 0.1045;

Vec3 checked_light(const RenderSettings& s) {
  const double len = glm::length(s.light);
  if (!std::isfinite(len) || len < 1e-9) {
    throw Error("the light's direction must be a finite non-zero vector");
  }
  const Vec3 l = s.light / len;
  if (l.y < kMinLightElevation) {
    throw Error(
        "the light must come from at least 6 degrees above the horizon (a direction "
        "travelling downwards), found elevation " +
        std::to_string(std::asin(std::clamp(l.y, -1.0, 1.0)) * kRadToDeg) + " degrees");
  }
  if (!(s.light_intensity >= 0.0 && s.light_intensity <= 10.0)) {
    throw Error("the light's intensity must lie in 0..10, found " +
                std::to_string(s.light_intensity));
  }
  return l;
}

}  // namespace

struct RenderResources {
  // Static.
  GpuBuffer vertices, indices;
  // Spheres by level of detail (kSphereLods), then the cube, then the cylinder.
  std::vector<MeshRange> meshes;
  GpuImage font;
  GpuImage shadow_map;
  VkFramebuffer shadow_framebuffer = VK_NULL_HANDLE;
  VkSampler font_sampler = VK_NULL_HANDLE, shadow_sampler = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  GpuBuffer globals;
  // Per frame, grown on demand.
  GpuBuffer instances, glyphs;
  size_t instance_capacity = 0, glyph_capacity = 0;
  // Size-dependent.
  GpuImage colour, depth, resolved;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  // Headless submission.
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  GpuBuffer readback;
};

Renderer::Renderer(GpuContext& gpu, const RenderSettings& settings)
    : gpu_(gpu), settings_(settings), res_(std::make_unique<RenderResources>()) {
  auto in = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!in(settings.width, 16, 8192) || !in(settings.height, 16, 8192)) {
    throw Error("image size must lie in 16..8192 pixels per side, found " +
                std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  if (!in(settings.shadow_map_size, 256, 8192)) {
    throw Error("shadow map size must lie in 256..8192, found " +
                std::to_string(settings.shadow_map_size));
  }
  light_ = checked_light(settings);
  Lighting lighting;
  lighting.ambient = kAmbient;
  lighting.light_dir = glm::vec3(light_);
  lighting.diffuse = (1.0f - kAmbient) * float(settings.light_intensity);
  lighting.sky = glm::vec3(kSky);
  pipelines_ = std::make_unique<Pipelines>(gpu, choose_formats(gpu), lighting);
  upload_static();
  create_size_dependent();
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = gpu.command_pool();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  vk_check(vkAllocateCommandBuffers(gpu.device(), &alloc, &res_->cmd), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence{};
  fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  vk_check(vkCreateFence(gpu.device(), &fence, nullptr, &res_->fence), "vkCreateFence");
}

Renderer::~Renderer() {
  VkDevice d = gpu_.device();
  vkDeviceWaitIdle(d);
  destroy_size_dependent();
  RenderResources& r = *res_;
  if (r.fence) vkDestroyFence(d, r.fence, nullptr);
  if (r.cmd) vkFreeCommandBuffers(d, gpu_.command_pool(), 1, &r.cmd);
  if (r.shadow_framebuffer) vkDestroyFramebuffer(d, r.shadow_framebuffer, nullptr);
  if (r.pool) vkDestroyDescriptorPool(d, r.pool, nullptr);
  if (r.font_sampler) vkDestroySampler(d, r.font_sampler, nullptr);
  if (r.shadow_sampler) vkDestroySampler(d, r.shadow_sampler, nullptr);
  for (GpuBuffer* b : {&r.vertices, &r.indices, &r.globals, &r.instances, &r.glyphs}) {
    gpu_.destroy(*b);
  }
  gpu_.destroy(r.font);
  gpu_.destroy(r.shadow_map);
}

void Renderer::upload_static() {
  RenderResources& r = *res_;
  VkDevice d = gpu_.device();
  // Meshes: one vertex and one index buffer holding all three.
  std::vector<Mesh> meshes;
  for (const SphereLod& l : kSphereLods) {
    meshes.push_back(l.frequency == 0 ? make_pentakis_sphere() : make_geodesic_sphere(l.frequency));
  }
  meshes.push_back(make_cube());
  meshes.push_back(make_cylinder(14));
  std::vector<Vertex> vertices;
  std::vector<uint16_t> indices;
  for (size_t i = 0; i < meshes.size(); ++i) {
    r.meshes.push_back(
        {uint32_t(indices.size()), uint32_t(meshes[i].indices.size()), int32_t(vertices.size())});
    vertices.insert(vertices.end(), meshes[i].vertices.begin(), meshes[i].vertices.end());
    indices.insert(indices.end(), meshes[i].indices.begin(), meshes[i].indices.end());
  }
  r.vertices =
      gpu_.create_buffer(vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(r.vertices.mapped, vertices.data(), vertices.size() * sizeof(Vertex));
  r.indices =
      gpu_.create_buffer(indices.size() * sizeof(uint16_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  std::memcpy(r.indices.mapped, indices.data(), indices.size() * sizeof(uint16_t));
  r.globals = gpu_.create_buffer(sizeof(GpuGlobals), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);

  // The font atlas, uploaded through a staging buffer.
  const std::vector<uint8_t> atlas = font_atlas();
  const uint32_t aw = kGlyphCells * kGlyphCellWidth, ah = kGlyphCellHeight;
  r.font = gpu_.create_image(aw, ah, VK_FORMAT_R8_UNORM, VK_SAMPLE_COUNT_1_BIT,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT);
  GpuBuffer staging = gpu_.create_buffer(atlas.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(staging.mapped, atlas.data(), atlas.size());
  const int shadow = settings_.shadow_map_size;
  r.shadow_map = gpu_.create_image(
      uint32_t(shadow), uint32_t(shadow), pipelines_->formats().shadow, VK_SAMPLE_COUNT_1_BIT,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
      VK_IMAGE_ASPECT_DEPTH_BIT);
  gpu_.run_once([&](VkCommandBuffer cmd) {
    image_barrier(cmd, r.font.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {aw, ah, 1};
    vkCmdCopyBufferToImage(cmd, staging.buffer, r.font.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &copy);
    image_barrier(cmd, r.font.image, VK_IMAGE_ASPECT_COLOR_BIT,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
    // The shadow map starts in the layout the main pass samples it in (frames without shadows
    // skip the shadow pass but still bind the map).
    image_barrier(cmd, r.shadow_map.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, 0, VK_ACCESS_SHADER_READ_BIT,
                  VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  });
  gpu_.destroy(staging);

  VkFramebufferCreateInfo fb{};
  fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fb.renderPass = pipelines_->shadow_pass();
  fb.attachmentCount = 1;
  fb.pAttachments = &r.shadow_map.view;
  fb.width = fb.height = uint32_t(shadow);
  fb.layers = 1;
  vk_check(vkCreateFramebuffer(d, &fb, nullptr, &r.shadow_framebuffer), "vkCreateFramebuffer");

  VkSamplerCreateInfo s{};
  s.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  s.magFilter = s.minFilter = VK_FILTER_NEAREST;
  s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  s.maxLod = 0.0f;
  vk_check(vkCreateSampler(d, &s, nullptr, &r.font_sampler), "vkCreateSampler");
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(gpu_.physical_device(), pipelines_->formats().shadow, &fp);
  const bool linear = fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  s.magFilter = s.minFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
  // Outside the map the white border (depth 1) reads as lit, so the shaders need no branch.
  s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  s.compareEnable = VK_TRUE;
  s.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  s.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  vk_check(vkCreateSampler(d, &s, nullptr, &r.shadow_sampler), "vkCreateSampler");

  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2}};
  VkDescriptorPoolCreateInfo pool{};
  pool.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pool.maxSets = 1;
  pool.poolSizeCount = 2;
  pool.pPoolSizes = sizes;
  vk_check(vkCreateDescriptorPool(d, &pool, nullptr, &r.pool), "vkCreateDescriptorPool");
  VkDescriptorSetLayout layout = pipelines_->set_layout();
  VkDescriptorSetAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  alloc.descriptorPool = r.pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  vk_check(vkAllocateDescriptorSets(d, &alloc, &r.set), "vkAllocateDescriptorSets");
  const VkDescriptorBufferInfo ubo{r.globals.buffer, 0, sizeof(GpuGlobals)};
  const VkDescriptorImageInfo shadow_info{r.shadow_sampler, r.shadow_map.view,
                                          VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL};
  const VkDescriptorImageInfo font_info{r.font_sampler, r.font.view,
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  std::array<VkWriteDescriptorSet, 3> w{};
  for (int i = 0; i < 3; ++i) {
    w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w[i].dstSet = r.set;
    w[i].dstBinding = uint32_t(i);
    w[i].descriptorCount = 1;
    w[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  }
  w[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  w[0].pBufferInfo = &ubo;
  w[1].pImageInfo = &shadow_info;
  w[2].pImageInfo = &font_info;
  vkUpdateDescriptorSets(d, 3, w.data(), 0, nullptr);
  ensure_capacity(256, 256);
}

void Renderer::create_size_dependent() {
  RenderResources& r = *res_;
  const PipelineFormats& f = pipelines_->formats();
  const uint32_t w = uint32_t(settings_.width), h = uint32_t(settings_.height);
  const bool msaa = f.samples != VK_SAMPLE_COUNT_1_BIT;
  r.resolved =
      gpu_.create_image(w, h, f.colour, VK_SAMPLE_COUNT_1_BIT,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                        VK_IMAGE_ASPECT_COLOR_BIT);
  if (msaa) {
    r.colour = gpu_.create_image(
        w, h, f.colour, f.samples,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
        VK_IMAGE_ASPECT_COLOR_BIT);
  }
  r.depth = gpu_.create_image(
      w, h, f.depth, f.samples,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
      VK_IMAGE_ASPECT_DEPTH_BIT);
  std::vector<VkImageView> views;
  if (msaa) {
    views = {r.colour.view, r.depth.view, r.resolved.view};
  } else {
    views = {r.resolved.view, r.depth.view};
  }
  VkFramebufferCreateInfo fb{};
  fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fb.renderPass = pipelines_->main_pass();
  fb.attachmentCount = uint32_t(views.size());
  fb.pAttachments = views.data();
  fb.width = w;
  fb.height = h;
  fb.layers = 1;
  vk_check(vkCreateFramebuffer(gpu_.device(), &fb, nullptr, &r.framebuffer), "vkCreateFramebuffer");
  r.readback = gpu_.create_buffer(VkDeviceSize(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void Renderer::destroy_size_dependent() {
  RenderResources& r = *res_;
  truth_.reset();
  if (r.framebuffer) vkDestroyFramebuffer(gpu_.device(), r.framebuffer, nullptr);
  r.framebuffer = VK_NULL_HANDLE;
  gpu_.destroy(r.colour);
  gpu_.destroy(r.depth);
  gpu_.destroy(r.resolved);
  gpu_.destroy(r.readback);
}

void Renderer::resize(int width, int height) {
  if (width == settings_.width && height == settings_.height) return;
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw Error("image size must lie in 16..8192 pixels per side");
  }
  vkDeviceWaitIdle(gpu_.device());
  destroy_size_dependent();
  settings_.width = width;
  settings_.height = height;
  create_size_dependent();
}

void Renderer::ensure_capacity(size_t instances, size_t glyphs) {
  RenderResources& r = *res_;
  if (instances > r.instance_capacity) {
    gpu_.destroy(r.instances);
    r.instance_capacity = std::max(instances, 2 * r.instance_capacity);
    r.instances = gpu_.create_buffer(r.instance_capacity * sizeof(GpuInstance),
                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  }
  if (glyphs > r.glyph_capacity) {
    gpu_.destroy(r.glyphs);
    r.glyph_capacity = std::max(glyphs, 2 * r.glyph_capacity);
    r.glyphs =
        gpu_.create_buffer(r.glyph_capacity * sizeof(GpuGlyph), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  }
}

namespace {

// Pixels covered by a unit length at clip-space w = 1 along the image's height.
double pixels_per_unit(const glm::mat4& view_proj, double pixels) {
  const glm::vec3 row1(view_proj[0][1], view_proj[1][1], view_proj[2][1]);
  return 0.5 * pixels * glm::length(row1);
}

}  // namespace

void Renderer::prepare(const DrawList& list, const CameraView& view) {
  RenderResources& r = *res_;
  const FrameInstances inst = build_instances(list);
  const std::vector<GpuGlyph> glyphs = build_overlay(list, view, settings_.width, settings_.height);
  draw_floor_ = list.floor;
  draw_shadows_ = list.shadows && !inst.casters.empty();
  // Without shadows the light's projection sends every point outside the map, onto its lit
  // border.
  glm::mat4 light = light_view_proj(inst.casters, light_, view.proj_exact * view.view_exact);
  if (!draw_shadows_) {
    light = glm::mat4(0.0f);
    light[3] = glm::vec4(3.0f, 3.0f, 0.0f, 1.0f);
  }

  // Instances of both passes in one buffer: per pass, spheres by level, boxes, cylinders.
  std::vector<GpuInstance> all;
  triangles_ = 0;
  std::vector<int> main_level;
  auto add_pass = [&](const glm::mat4& vp, double pixels, std::vector<ShapeDraw>& draws) {
    draws.clear();
    std::vector<int> level = sphere_levels(inst.spheres, vp, pixels_per_unit(vp, pixels));
    if (main_level.empty()) {
      main_level = level;
    } else {
      // A caster finer than the surface it shades pokes out of it and shadows it in blotches:
      // the shadow pass never uses more detail than the main pass.
      for (size_t i = 0; i < level.size(); ++i) level[i] = std::min(level[i], main_level[i]);
    }
    auto add = [&](int mesh, auto&& select, const std::vector<GpuInstance>& from) {
      const uint32_t first = uint32_t(all.size());
      for (size_t i = 0; i < from.size(); ++i) {
        if (select(i)) all.push_back(from[i]);
      }
      const uint32_t n = uint32_t(all.size()) - first;
      if (n > 0) draws.push_back({mesh, first, n});
      triangles_ += (long long)n * r.meshes[mesh].index_count / 3;
    };
    for (int l = 0; l < kSphereLodCount; ++l) {
      add(
          l, [&](size_t i) { return level[i] == l; }, inst.spheres);
    }
    add(
        kSphereLodCount, [](size_t) { return true; }, inst.boxes);
    add(
        kSphereLodCount + 1, [](size_t) { return true; }, inst.cylinders);
  };
  add_pass(view.view_proj, settings_.height, main_draws_);
  if (draw_shadows_) {
    // The shadow's outline is filtered and seen at a slant: half the detail suffices.
    add_pass(light, 0.5 * settings_.shadow_map_size, shadow_draws_);
  } else {
    shadow_draws_.clear();
  }
  glyph_count_ = glyphs.size();
  ensure_capacity(all.size(), glyph_count_);
  if (!all.empty()) std::memcpy(r.instances.mapped, all.data(), all.size() * sizeof(GpuInstance));
  if (!glyphs.empty()) {
    std::memcpy(r.glyphs.mapped, glyphs.data(), glyphs.size() * sizeof(GpuGlyph));
  }

  GpuGlobals g{};
  g.view_proj = view.view_proj;
  g.light_view_proj = light;
  // w: how far a surface's shadow lookup moves out along its normal, in metres — 1.5 shadow
  // texels (the map's side spans 2 / |row 0| metres), so a slanted lit surface no longer
  // shadows itself in stripes (acne) and curved ones get a clean terminator.
  const float texel = 2.0f / (glm::length(glm::vec3(light[0][0], light[1][0], light[2][0])) *
                              float(settings_.shadow_map_size));
  g.light_dir = glm::vec4(glm::vec3(light_), draw_shadows_ ? 1.5f * texel : 0.0f);
  g.camera_pos = glm::vec4(glm::vec3(view.eye), 1.0f);
  // The floor is centred on the grid line nearest to the middle of what is drawn.
  const Vec3 c = inst.casters.empty() ? Vec3(0.0) : inst.casters.centre();
  g.floor_area = glm::vec4(
      float(std::round(c.x / kGridSpacing) * kGridSpacing),
      float(std::round(c.z / kGridSpacing) * kGridSpacing),
      float(std::clamp(3.0 * inst.casters.radius(), kFloorMinHalfSize, kFloorMaxHalfSize)),
      float(kGridSpacing));
  g.viewport = glm::vec4(float(settings_.width), float(settings_.height), 1.0f / settings_.width,
                         1.0f / settings_.height);
  g.floor_shadow = draw_shadows_ ? shadow_footprint(inst.casters, light_) : glm::vec4(0.0f);
  std::memcpy(r.globals.mapped, &g, sizeof g);
  triangles_ += (draw_floor_ ? 18 : 0) + 2 * (long long)glyph_count_;
}

void Renderer::record(VkCommandBuffer cmd) const {
  const RenderResources& r = *res_;
  const Pipelines& p = *pipelines_;
  const VkDeviceSize zero = 0;
  auto draw_meshes = [&](VkCommandBuffer c, const std::vector<ShapeDraw>& draws) {
    vkCmdBindVertexBuffers(c, 0, 1, &r.vertices.buffer, &zero);
    vkCmdBindVertexBuffers(c, 1, 1, &r.instances.buffer, &zero);
    vkCmdBindIndexBuffer(c, r.indices.buffer, 0, VK_INDEX_TYPE_UINT16);
    for (const ShapeDraw& d : draws) {
      const MeshRange& m = r.meshes[d.mesh];
      vkCmdDrawIndexed(c, m.index_count, d.count, m.first_index, m.vertex_offset, d.first_instance);
    }
  };
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout(), 0, 1, &r.set, 0,
                          nullptr);
  if (draw_shadows_) {
    const uint32_t s = uint32_t(settings_.shadow_map_size);
    VkClearValue clear{};
    clear.depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = p.shadow_pass();
    begin.framebuffer = r.shadow_framebuffer;
    begin.renderArea = {{0, 0}, {s, s}};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    const VkViewport vp{0.0f, 0.0f, float(s), float(s), 0.0f, 1.0f};
    const VkRect2D sc{{0, 0}, {s, s}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.shadow());
    draw_meshes(cmd, shadow_draws_);
    vkCmdEndRenderPass(cmd);
  }
  const uint32_t w = uint32_t(settings_.width), h = uint32_t(settings_.height);
  std::array<VkClearValue, 3> clear{};
  clear[0].color = {{kSky.r, kSky.g, kSky.b, 1.0f}};
  clear[1].depthStencil = {1.0f, 0};
  clear[2].color = clear[0].color;
  VkRenderPassBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  begin.renderPass = p.main_pass();
  begin.framebuffer = r.framebuffer;
  begin.renderArea = {{0, 0}, {w, h}};
  begin.clearValueCount = p.formats().samples != VK_SAMPLE_COUNT_1_BIT ? 3 : 2;
  begin.pClearValues = clear.data();
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  const VkViewport vp{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
  const VkRect2D sc{{0, 0}, {w, h}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
  if (draw_floor_) {
    // The middle cell (where shadows can fall) with the shadow lookup, the rest without.
    if (draw_shadows_) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.floor());
      vkCmdDraw(cmd, 6, 1, 0, 0);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.floor_unshadowed());
    vkCmdDraw(cmd, draw_shadows_ ? 48 : 54, 1, draw_shadows_ ? 6 : 0, 0);
  }
  if (!main_draws_.empty()) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.mesh());
    draw_meshes(cmd, main_draws_);
  }
  if (glyph_count_ > 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.overlay());
    vkCmdBindVertexBuffers(cmd, 0, 1, &r.glyphs.buffer, &zero);
    vkCmdDraw(cmd, 6, uint32_t(glyph_count_), 0, 0);
  }
  vkCmdEndRenderPass(cmd);
}

VkImage Renderer::output_image() const { return res_->resolved.image; }

Image Renderer::render(const DrawList& list, const Camera& camera) {
  validate(list);
  const CameraView view = resolve_camera(camera, camera_framing(camera, list),
                                         double(settings_.width) / settings_.height);
  return render(list, view);
}

Image Renderer::render(const DrawList& list, const CameraView& view) {
  return submit(list, view, nullptr);
}

Image Renderer::render(const DrawList& list, const CameraView& view, GroundTruth& truth) {
  if (!truth_) {
    truth_ = std::make_unique<GroundTruthPass>(
        gpu_, pipelines_->formats().depth, pipelines_->layout(), settings_.width, settings_.height);
  }
  Image image = submit(list, view, &truth);
  truth = truth_->read();
  return image;
}

void Renderer::record_ground_truth(VkCommandBuffer cmd) {
  const RenderResources& r = *res_;
  truth_->begin(cmd);
  if (draw_floor_) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, truth_->floor());
    vkCmdDraw(cmd, 6, 1, 0, 0);
  }
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &r.vertices.buffer, &zero);
  vkCmdBindVertexBuffers(cmd, 1, 1, &r.instances.buffer, &zero);
  vkCmdBindIndexBuffer(cmd, r.indices.buffer, 0, VK_INDEX_TYPE_UINT16);
  // The colour pass's draws: spheres by level (ellipsoids), boxes, cylinders.
  for (const ShapeDraw& d : main_draws_) {
    const TruthSurface s = d.mesh < kSphereLodCount    ? TruthSurface::kEllipsoid
                           : d.mesh == kSphereLodCount ? TruthSurface::kPlanar
                                                       : TruthSurface::kCylinder;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, truth_->shape(s));
    const MeshRange& m = r.meshes[d.mesh];
    vkCmdDrawIndexed(cmd, m.index_count, d.count, m.first_index, m.vertex_offset, d.first_instance);
  }
  truth_->end(cmd);
}

Image Renderer::submit(const DrawList& list, const CameraView& view, GroundTruth* truth) {
  validate(list);
  RenderResources& r = *res_;
  prepare(list, view);
  vk_check(vkResetCommandBuffer(r.cmd, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(r.cmd, &begin), "vkBeginCommandBuffer");
  record(r.cmd);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {uint32_t(settings_.width), uint32_t(settings_.height), 1};
  vkCmdCopyImageToBuffer(r.cmd, r.resolved.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         r.readback.buffer, 1, &copy);
  if (truth) record_ground_truth(r.cmd);
  VkMemoryBarrier host{};
  host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(r.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &host, 0, nullptr, 0, nullptr);
  vk_check(vkEndCommandBuffer(r.cmd), "vkEndCommandBuffer");
  VkSubmitInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  info.commandBufferCount = 1;
  info.pCommandBuffers = &r.cmd;
  vk_check(vkQueueSubmit(gpu_.queue(), 1, &info, r.fence), "vkQueueSubmit");
  vk_check(vkWaitForFences(gpu_.device(), 1, &r.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  vk_check(vkResetFences(gpu_.device(), 1, &r.fence), "vkResetFences");
  // Copied straight from the mapped buffer (no fill of a fresh image first).
  Image out;
  out.width = settings_.width;
  out.height = settings_.height;
  const uint8_t* bytes = static_cast<const uint8_t*>(r.readback.mapped);
  out.rgba.assign(bytes, bytes + size_t(out.width) * out.height * 4);
  return out;
}

}  // namespace shaker::render
