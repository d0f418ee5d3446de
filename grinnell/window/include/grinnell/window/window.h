#pragma once
// A window that shows a video frame exactly: one device pixel to one window pixel (or to a
// whole-number square of them, nearest neighbour), the RGB bytes as they are, no colour
// conversion, no filtering. GLFW and OpenGL (a texture blitted to the default framebuffer).
// It opens at the asked scale; when it is resized the frame is drawn at the largest whole-number
// scale that fits (at least 1), centred, the rest black.
//
// The window never changes a pixel on its own: what it shows is the frame it was given.
// One window per process: it initialises GLFW when it opens and terminates it when it closes,
// and its calls belong on the thread that opened it.
#include <functional>
#include <memory>
#include <string>

#include <grinnell/device/video.h>

namespace grinnell::window {

struct WindowOptions {
  int scale = 1;  // whole-number enlargement, 1 to 4
  std::string title = "GMR-27";
  std::string className = "gmr27";  // WM_CLASS: the program's name
};

// Where the frame is drawn in the window: its top-left corner and the scale, in window pixels.
struct Placement {
  int left = 0, top = 0, scale = 1;
};

// The placement of a width x height frame in a windowWidth x windowHeight window: the largest
// whole-number scale that fits (at least 1), centred.
Placement placeFrame(int width, int height, int windowWidth, int windowHeight);

class Window {
 public:
  // Opens a width x height frame's window (times the scale). With no display (or no OpenGL)
  // returns nothing and sets `error` to a message that says so and what to do instead.
  static std::unique_ptr<Window> open(int width, int height, const WindowOptions& options,
                                      std::string& error);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Uploads the frame and shows it (a frame of another size than the window's is refused: the
  // window is made for one device).
  void present(const device::VideoFrame& frame);

  // The window's pixels as presented, row 0 at the top, the window's full size (at first the
  // frame size times the scale): glReadPixels of the default framebuffer after the last
  // presented frame is drawn into it again.
  device::VideoFrame screenshot() const;

  void pollEvents();
  void waitEvents(double seconds);
  bool closeRequested() const;

  // Key presses (and repeats), as GLFW key codes with modifier bits, and typed characters.
  void setKeyHandler(std::function<void(int key, int mods)> handler);
  void setCharHandler(std::function<void(unsigned codepoint)> handler);
  // A press of the left mouse button over the frame: the frame pixel under the pointer (column,
  // row from the top), whatever the window's scale. Presses off the frame are ignored.
  void setClickHandler(std::function<void(int column, int row)> handler);

  void setTitle(const std::string& title);
  // Asks the window system for a new size (as a user's resize does); the picture is placed
  // again when the new size arrives with the events.
  void resize(int width, int height);
  const std::string& title() const { return m_title; }

  // The frame pixel at window pixel (x, y), or false when it is off the frame.
  bool frameAt(double x, double y, int& column, int& row) const;
  // Where the frame is drawn now (placeFrame() for the window's size).
  Placement placement() const;

  int scale() const { return placement().scale; }

 private:
  struct Gl;
  Window() = default;
  void draw() const;  // the texture, blitted upright and scaled into the back buffer
  void redraw();      // draw() and swap: the last frame again, after a resize

  int m_width = 0;
  int m_height = 0;
  std::string m_title;
  std::unique_ptr<Gl> m_gl;
  std::function<void(int, int)> m_onKey;
  std::function<void(unsigned)> m_onChar;
  std::function<void(int, int)> m_onClick;
};

}  // namespace grinnell::window
