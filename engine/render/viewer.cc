#include "render/viewer.h"

#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "render/gpu_context.h"
#include "render/renderer.h"
#include "render/swapchain.h"

// Last: Xlib defines macros (None, Status, Bool) that other headers must not see.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

// GLFW's X11 accessors, as glfw3native.h declares them (that header also wants the Xrandr
// headers, which nothing else here needs).
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

namespace shaker::render {

namespace {

std::string& glfw_last_error() {
  static std::string e;
  return e;
}

void on_glfw_error(int, const char* description) { glfw_last_error() = description; }

constexpr const char* kUseHeadless =
    "render headless with --out DIR instead, or start an X server (e.g. Xvfb :99 & "
    "DISPLAY=:99 shaker ...)";

// The bottom strip of the window, as a fraction of its height, that scrubs when dragged.
constexpr double kScrubStrip = 0.06;

}  // namespace

struct Viewer::Impl {
  GLFWwindow* window = nullptr;
  std::unique_ptr<GpuContext> gpu;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<Swapchain> swapchain;
  ViewerState state;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkSemaphore acquired = VK_NULL_HANDLE;
  bool recreate = false;
  double last_time = 0.0;
  enum class Drag { kNone, kOrbit, kPan, kScrub } drag = Drag::kNone;
  double mouse_x = 0.0, mouse_y = 0.0;

  Impl(const FrameSequence& seq, const std::vector<Camera>& cameras) : state(seq, cameras) {}
  ~Impl() {
    if (gpu) {
      VkDevice d = gpu->device();
      vkDeviceWaitIdle(d);
      if (acquired) vkDestroySemaphore(d, acquired, nullptr);
      if (fence) vkDestroyFence(d, fence, nullptr);
      if (cmd) vkFreeCommandBuffers(d, gpu->command_pool(), 1, &cmd);
    }
    swapchain.reset();
    renderer.reset();
    gpu.reset();  // destroys the surface before its window
    if (window) glfwDestroyWindow(window);
    glfwTerminate();
  }

  void key(int key, int action, int mods);
  void button(int button, int action);
  void cursor(double x, double y);
  void resize_if_needed();
};

void Viewer::Impl::key(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  const bool repeatable = key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT ||
                          key == GLFW_KEY_LEFT_BRACKET || key == GLFW_KEY_RIGHT_BRACKET;
  if (action == GLFW_REPEAT && !repeatable) return;
  const int second = std::max(1, int(std::lround(state.fps())));
  switch (key) {
    case GLFW_KEY_ESCAPE:
      glfwSetWindowShouldClose(window, GLFW_TRUE);
      break;
    case GLFW_KEY_SPACE:
      state.toggle_play();
      break;
    case GLFW_KEY_RIGHT:
      state.step(1);
      break;
    case GLFW_KEY_LEFT:
      state.step(-1);
      break;
    case GLFW_KEY_RIGHT_BRACKET:
      state.step(second);
      break;
    case GLFW_KEY_LEFT_BRACKET:
      state.step(-second);
      break;
    case GLFW_KEY_HOME:
      state.first_frame();
      break;
    case GLFW_KEY_END:
      state.last_frame();
      break;
    case GLFW_KEY_TAB:
      state.next_actor((mods & GLFW_MOD_SHIFT) ? -1 : 1);
      break;
    case GLFW_KEY_C:
      state.next_camera(1);
      break;
    case GLFW_KEY_F:
      state.reset_camera();
      break;
    default:
      break;
  }
}

void Viewer::Impl::button(int button, int action) {
  if (action == GLFW_RELEASE) {
    drag = Drag::kNone;
    return;
  }
  int w = 0, h = 0;
  glfwGetWindowSize(window, &w, &h);
  glfwGetCursorPos(window, &mouse_x, &mouse_y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    drag = (shift || mouse_y > (1.0 - kScrubStrip) * h) ? Drag::kScrub : Drag::kOrbit;
    if (drag == Drag::kScrub && w > 0) state.scrub(mouse_x / w);
  } else {
    drag = Drag::kPan;
  }
}

void Viewer::Impl::cursor(double x, double y) {
  const double dx = x - mouse_x, dy = y - mouse_y;
  mouse_x = x;
  mouse_y = y;
  int w = 0, h = 0;
  glfwGetWindowSize(window, &w, &h);
  if (w <= 0 || h <= 0) return;
  switch (drag) {
    case Drag::kOrbit:
      state.orbit(-dx * 0.008, dy * 0.008);
      break;
    case Drag::kPan:
      state.pan(-dx / h, dy / h);
      break;
    case Drag::kScrub:
      state.scrub(x / w);
      break;
    case Drag::kNone:
      break;
  }
}

void Viewer::Impl::resize_if_needed() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  const VkExtent2D e = swapchain->extent();
  if (!recreate && uint32_t(w) == e.width && uint32_t(h) == e.height) return;
  vkDeviceWaitIdle(gpu->device());
  swapchain->recreate(w, h);
  const VkExtent2D n = swapchain->extent();
  renderer->resize(int(n.width), int(n.height));
  recreate = false;
}

Viewer::Viewer(const FrameSequence& seq, const std::vector<Camera>& cameras, const ViewerOptions& o)
    : impl_(std::make_unique<Impl>(seq, cameras)) {
  require_display();
  const char* display = std::getenv("DISPLAY");
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    throw Error("cannot open the display '" + std::string(display) + "' (" + glfw_last_error() +
                "): " + kUseHeadless);
  }
  if (!glfwVulkanSupported()) {
    throw Error(
        "no Vulkan driver for the window: install the Debian packages 'libvulkan1' and "
        "'mesa-vulkan-drivers' (lavapipe), or your GPU's Vulkan driver");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  Impl& m = *impl_;
  m.window = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!m.window) throw Error("cannot create the window: " + glfw_last_error());
  glfwSetWindowUserPointer(m.window, &m);
  glfwSetKeyCallback(m.window, [](GLFWwindow* w, int key, int, int action, int mods) {
    static_cast<Impl*>(glfwGetWindowUserPointer(w))->key(key, action, mods);
  });
  glfwSetMouseButtonCallback(m.window, [](GLFWwindow* w, int button, int action, int) {
    static_cast<Impl*>(glfwGetWindowUserPointer(w))->button(button, action);
  });
  glfwSetCursorPosCallback(m.window, [](GLFWwindow* w, double x, double y) {
    static_cast<Impl*>(glfwGetWindowUserPointer(w))->cursor(x, y);
  });
  glfwSetScrollCallback(m.window, [](GLFWwindow* w, double, double y) {
    static_cast<Impl*>(glfwGetWindowUserPointer(w))->state.zoom(y);
  });

  GpuOptions g;
  g.device = o.device;
  g.validation = o.validation;
  uint32_t n = 0;
  const char** ext = glfwGetRequiredInstanceExtensions(&n);
  for (uint32_t i = 0; i < n; ++i) g.instance_extensions.push_back(ext[i]);
  GLFWwindow* window = m.window;
  g.make_surface = [window](VkInstance instance) {
    VkSurfaceKHR s = VK_NULL_HANDLE;
    vk_check(glfwCreateWindowSurface(instance, window, nullptr, &s), "glfwCreateWindowSurface");
    return s;
  };
  m.gpu = std::make_unique<GpuContext>(g);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(m.window, &fw, &fh);
  m.swapchain = std::make_unique<Swapchain>(*m.gpu, fw, fh);
  const VkExtent2D e = m.swapchain->extent();
  RenderSettings rs{int(e.width), int(e.height)};
  rs.light = o.light;
  rs.light_intensity = o.light_intensity;
  m.renderer = std::make_unique<Renderer>(*m.gpu, rs);

  VkDevice d = m.gpu->device();
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = m.gpu->command_pool();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  vk_check(vkAllocateCommandBuffers(d, &alloc, &m.cmd), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence{};
  fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  vk_check(vkCreateFence(d, &fence, nullptr, &m.fence), "vkCreateFence");
  VkSemaphoreCreateInfo sem{};
  sem.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  vk_check(vkCreateSemaphore(d, &sem, nullptr, &m.acquired), "vkCreateSemaphore");
  if (o.start_playing) m.state.toggle_play();
  m.last_time = glfwGetTime();
}

Viewer::~Viewer() = default;

ViewerState& Viewer::state() { return impl_->state; }

void Viewer::resize_window(int width, int height) {
  glfwSetWindowSize(impl_->window, width, height);
  glfwPollEvents();
}

bool Viewer::draw_frame() {
  Impl& m = *impl_;
  glfwPollEvents();
  if (glfwWindowShouldClose(m.window)) return false;
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(m.window, &fw, &fh);
  if (fw == 0 || fh == 0) {  // minimised
    glfwWaitEventsTimeout(0.1);
    return true;
  }
  const double now = glfwGetTime();
  m.state.advance(now - m.last_time);
  m.last_time = now;

  VkDevice d = m.gpu->device();
  vk_check(vkWaitForFences(d, 1, &m.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  m.resize_if_needed();
  uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(d, m.swapchain->handle(), UINT64_MAX, m.acquired,
                                     VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    m.recreate = true;
    return true;
  }
  if (r != VK_SUBOPTIMAL_KHR) vk_check(r, "vkAcquireNextImageKHR");
  vk_check(vkResetFences(d, 1, &m.fence), "vkResetFences");

  const DrawList list = m.state.frame_list();
  const VkExtent2D e = m.swapchain->extent();
  m.renderer->prepare(list, m.state.view(list, double(e.width) / e.height));
  vk_check(vkResetCommandBuffer(m.cmd, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(m.cmd, &begin), "vkBeginCommandBuffer");
  m.renderer->record(m.cmd);
  // The headless frame, copied pixel for pixel (a same-size blit converts RGBA to the
  // swapchain's channel order and nothing else).
  const VkImage target = m.swapchain->image(index);
  image_barrier(m.cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstSubresource = blit.srcSubresource;
  blit.srcOffsets[1] = {int32_t(e.width), int32_t(e.height), 1};
  blit.dstOffsets[1] = blit.srcOffsets[1];
  vkCmdBlitImage(m.cmd, m.renderer->output_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  image_barrier(m.cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_ACCESS_TRANSFER_WRITE_BIT, 0,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  vk_check(vkEndCommandBuffer(m.cmd), "vkEndCommandBuffer");

  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  const VkSemaphore done = m.swapchain->render_done(index);
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &m.acquired;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &m.cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &done;
  vk_check(vkQueueSubmit(m.gpu->queue(), 1, &submit, m.fence), "vkQueueSubmit");
  VkPresentInfoKHR present{};
  present.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &done;
  const VkSwapchainKHR sc = m.swapchain->handle();
  present.swapchainCount = 1;
  present.pSwapchains = &sc;
  present.pImageIndices = &index;
  r = vkQueuePresentKHR(m.gpu->queue(), &present);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
    m.recreate = true;
  } else {
    vk_check(r, "vkQueuePresentKHR");
  }
  return true;
}

void Viewer::run() {
  while (draw_frame()) {
  }
}

Image Viewer::screenshot() const {
  const Impl& m = *impl_;
  vkDeviceWaitIdle(m.gpu->device());
  Display* display = glfwGetX11Display();
  const Window window = glfwGetX11Window(m.window);
  XSync(display, False);
  XWindowAttributes a;
  if (!XGetWindowAttributes(display, window, &a)) throw Error("cannot read the window's size");
  XImage* x =
      XGetImage(display, window, 0, 0, unsigned(a.width), unsigned(a.height), AllPlanes, ZPixmap);
  if (!x) throw Error("cannot read the window's pixels from the X server");
  auto channel = [](unsigned long pixel, unsigned long mask) {
    if (mask == 0) return uint8_t(0);
    int shift = 0;
    while (!((mask >> shift) & 1)) ++shift;
    const unsigned long max = mask >> shift;
    return uint8_t(((pixel & mask) >> shift) * 255 / max);
  };
  Image out(a.width, a.height);
  for (int y = 0; y < a.height; ++y) {
    for (int px = 0; px < a.width; ++px) {
      const unsigned long p = XGetPixel(x, px, y);
      uint8_t* o = out.pixel(px, y);
      o[0] = channel(p, x->red_mask);
      o[1] = channel(p, x->green_mask);
      o[2] = channel(p, x->blue_mask);
      o[3] = 255;
    }
  }
  XDestroyImage(x);
  return out;
}

std::shared_ptr<const ValidationLog> Viewer::validation_log() const {
  return impl_->gpu->shared_validation_log();
}

std::vector<std::string> Viewer::validation_messages() const {
  const ValidationLog* log = impl_->gpu->validation_log();
  return log ? log->messages() : std::vector<std::string>{};
}

void require_display() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    throw Error("the viewer needs a display and DISPLAY is not set: " + std::string(kUseHeadless));
  }
}

void run_viewer(const FrameSequence& seq, const std::vector<Camera>& cameras,
                const ViewerOptions& options) {
  Viewer v(seq, cameras, options);
  v.run();
}

}  // namespace shaker::render
