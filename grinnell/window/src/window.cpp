// The window: GLFW for the window and its events, OpenGL for the picture.
//
// The frame goes into an RGB8 texture as its bytes are (unpack alignment 1), and one
// glBlitFramebuffer with GL_NEAREST copies it, flipped so that frame row 0 is the top, to the
// default framebuffer at a whole-number scale (the largest that fits the window, centred: a
// resized window keeps whole device pixels). No sRGB framebuffer is asked for and
// GL_FRAMEBUFFER_SRGB and dithering are off, so the window's pixels are the frame's bytes
// (checked under Xvfb by tests/grinnell/window_test.cpp).
//
// FIDELITY: the 1984 picture was on a colour monitor refreshed 30 times a second; here a window
// shows the video output exactly, when the host loop presents it (at each box, and at most 60
// times a second between boxes).
#define GL_GLEXT_PROTOTYPES
#define GLFW_INCLUDE_GLEXT
#include <GLFW/glfw3.h>

#include <grinnell/window/window.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace grinnell::window {
namespace {

std::string g_glfwError;  // the last message from GLFW's error callback

void onGlfwError(int, const char* description) {
  g_glfwError = description ? description : "unknown error";
}

}  // namespace

Placement placeFrame(int width, int height, int windowWidth, int windowHeight) {
  Placement p;
  if (width < 1 || height < 1) return p;
  p.scale = std::max(1, std::min(windowWidth / width, windowHeight / height));
  p.left = (windowWidth - width * p.scale) / 2;
  p.top = (windowHeight - height * p.scale) / 2;
  return p;
}

namespace {

// Why GLFW could not start, and what to do instead.
std::string noDisplay() {
  const char* display = std::getenv("DISPLAY");
  return std::string("no display") +
         (display && *display ? " at DISPLAY=" + std::string(display) : " (DISPLAY is not set)") +
         ": " + g_glfwError + "; use -o FILE to write the picture to a file, or run under xvfb-run";
}

// The window asked of GLFW: resizable, with the program's X class, 8 bits a gun without sRGB,
// double-buffered, OpenGL 3.0.
void setWindowHints(const WindowOptions& options) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHintString(GLFW_X11_CLASS_NAME, options.className.c_str());
  glfwWindowHintString(GLFW_X11_INSTANCE_NAME, options.className.c_str());
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_RED_BITS, 8);
  glfwWindowHint(GLFW_GREEN_BITS, 8);
  glfwWindowHint(GLFW_BLUE_BITS, 8);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
}

// The texture each frame is drawn into, 8 bits a gun, nearest-neighbour scaled, and the
// framebuffer it is read through. False when the driver cannot read from it.
bool makeFrameTexture(int width, int height, GLuint& texture, GLuint& framebuffer) {
  glDisable(GL_DITHER);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  return glCheckFramebufferStatus(GL_READ_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

// A black window.
void showBlack(GLFWwindow* win) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glfwSwapBuffers(win);
}

}  // namespace

struct Window::Gl {
  GLFWwindow* window = nullptr;
  GLuint texture = 0;
  GLuint framebuffer = 0;
};

namespace {
// What to do instead when there is no window to be had.
const char* const USE_A_FILE = "; use -o FILE to write the picture to a file";
}  // namespace

std::unique_ptr<Window> Window::open(int width, int height, const WindowOptions& options,
                                     std::string& error) {
  if (width < 1 || height < 1 || options.scale < 1 || options.scale > 4) {
    error = "the window takes a frame of at least 1 x 1 and a scale of 1 to 4";
    return nullptr;
  }
  glfwSetErrorCallback(onGlfwError);
  g_glfwError.clear();
  if (!glfwInit()) {
    error = noDisplay();
    return nullptr;
  }
  setWindowHints(options);
  const int w = width * options.scale, h = height * options.scale;
  GLFWwindow* win = glfwCreateWindow(w, h, options.title.c_str(), nullptr, nullptr);
  if (!win) {
    error = "cannot open a window with OpenGL 3.0: " + g_glfwError + USE_A_FILE;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(0);  // the device's loop paces itself; never wait for a vertical blank

  std::unique_ptr<Window> self(new Window());
  self->m_width = width;
  self->m_height = height;
  self->m_title = options.title;
  self->m_gl = std::make_unique<Gl>();
  Gl& gl = *self->m_gl;
  gl.window = win;
  glfwSetWindowUserPointer(win, self.get());
  glfwSetKeyCallback(win, [](GLFWwindow* wnd, int key, int, int action, int mods) {
    auto* me = static_cast<Window*>(glfwGetWindowUserPointer(wnd));
    if (me && me->m_onKey && (action == GLFW_PRESS || action == GLFW_REPEAT))
      me->m_onKey(key, mods);
  });
  glfwSetCharCallback(win, [](GLFWwindow* wnd, unsigned codepoint) {
    auto* me = static_cast<Window*>(glfwGetWindowUserPointer(wnd));
    if (me && me->m_onChar) me->m_onChar(codepoint);
  });
  glfwSetMouseButtonCallback(win, [](GLFWwindow* wnd, int button, int action, int) {
    auto* me = static_cast<Window*>(glfwGetWindowUserPointer(wnd));
    if (!me || !me->m_onClick || button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(wnd, &x, &y);
    int column = 0, row = 0;
    if (me->frameAt(x, y, column, row)) me->m_onClick(column, row);
  });
  glfwSetFramebufferSizeCallback(win, [](GLFWwindow* wnd, int, int) {
    auto* me = static_cast<Window*>(glfwGetWindowUserPointer(wnd));
    if (me) me->redraw();
  });

  if (!makeFrameTexture(width, height, gl.texture, gl.framebuffer)) {
    error = std::string("the OpenGL driver cannot read from an RGB8 texture") + USE_A_FILE;
    return nullptr;
  }
  showBlack(win);  // until the first frame
  return self;
}

Window::~Window() {
  if (!m_gl) return;
  if (m_gl->window) {
    glfwMakeContextCurrent(m_gl->window);
    if (m_gl->framebuffer) glDeleteFramebuffers(1, &m_gl->framebuffer);
    if (m_gl->texture) glDeleteTextures(1, &m_gl->texture);
    glfwDestroyWindow(m_gl->window);
  }
  glfwTerminate();
}

void Window::present(const device::VideoFrame& frame) {
  if (frame.width != m_width || frame.height != m_height ||
      frame.rgb.size() != std::size_t(m_width) * std::size_t(m_height) * 3) {
    return;
  }
  glfwMakeContextCurrent(m_gl->window);
  glBindTexture(GL_TEXTURE_2D, m_gl->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  // Texture row r is frame row r (the top line first); the blit turns it upright.
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, m_width, m_height, GL_RGB, GL_UNSIGNED_BYTE,
                  frame.rgb.data());
  draw();
  glfwSwapBuffers(m_gl->window);
}

void Window::redraw() {
  glfwMakeContextCurrent(m_gl->window);
  draw();
  glfwSwapBuffers(m_gl->window);
}

Placement Window::placement() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(m_gl->window, &w, &h);
  return placeFrame(m_width, m_height, w, h);
}

bool Window::frameAt(double x, double y, int& column, int& row) const {
  // The pointer is in screen coordinates; the picture is placed in framebuffer pixels.
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(m_gl->window, &ww, &wh);
  glfwGetFramebufferSize(m_gl->window, &fw, &fh);
  if (ww > 0 && wh > 0) {
    x *= double(fw) / double(ww);
    y *= double(fh) / double(wh);
  }
  const Placement p = placement();
  const double cx = std::floor((x - p.left) / p.scale), cy = std::floor((y - p.top) / p.scale);
  if (cx < 0 || cy < 0 || cx >= m_width || cy >= m_height) return false;
  column = int(cx);
  row = int(cy);
  return true;
}

void Window::draw() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_gl->framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glDrawBuffer(GL_BACK);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(m_gl->window, &fw, &fh);
  glViewport(0, 0, fw, fh);
  glClear(GL_COLOR_BUFFER_BIT);
  // OpenGL's rows count from the bottom: the frame's top row goes to the placement's top.
  const Placement p = placement();
  const int x0 = p.left, x1 = p.left + m_width * p.scale;
  const int yTop = fh - p.top, yBottom = yTop - m_height * p.scale;
  glBlitFramebuffer(0, 0, m_width, m_height, x0, yTop, x1, yBottom, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
}

// Mesa's front buffer reads back black under Xvfb, so the presented frame (the texture is
// unchanged since present) is drawn again into the back buffer and read there, before any swap.
device::VideoFrame Window::screenshot() const {
  device::VideoFrame shot;
  glfwGetFramebufferSize(m_gl->window, &shot.width, &shot.height);
  shot.rgb.resize(std::size_t(shot.width) * std::size_t(shot.height) * 3);
  glfwMakeContextCurrent(m_gl->window);
  draw();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  std::vector<std::uint8_t> bottomUp(shot.rgb.size());
  glReadPixels(0, 0, shot.width, shot.height, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
  const std::size_t row = std::size_t(shot.width) * 3;
  for (int r = 0; r < shot.height; ++r) {
    std::memcpy(shot.rgb.data() + std::size_t(r) * row,
                bottomUp.data() + std::size_t(shot.height - 1 - r) * row, row);
  }
  return shot;
}

void Window::pollEvents() { glfwPollEvents(); }

void Window::waitEvents(double seconds) {
  if (seconds > 0.0) {
    glfwWaitEventsTimeout(seconds);
  } else {
    glfwPollEvents();
  }
}

bool Window::closeRequested() const { return glfwWindowShouldClose(m_gl->window) != 0; }

void Window::setKeyHandler(std::function<void(int, int)> handler) { m_onKey = std::move(handler); }

void Window::setCharHandler(std::function<void(unsigned)> handler) {
  m_onChar = std::move(handler);
}

void Window::setClickHandler(std::function<void(int, int)> handler) {
  m_onClick = std::move(handler);
}

void Window::resize(int width, int height) { glfwSetWindowSize(m_gl->window, width, height); }

void Window::setTitle(const std::string& title) {
  if (title == m_title) return;
  m_title = title;
  glfwSetWindowTitle(m_gl->window, m_title.c_str());
}

}  // namespace grinnell::window
