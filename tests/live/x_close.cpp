// x_close TITLE: asks the X window whose title begins with TITLE to close as a window manager's close button does,
// with a WM_DELETE_WINDOW client message (the program sees a close request, not a key). Exit 0
// when the message was sent, 1 when no such window exists or there is no display.
#include <cstdio>
#include <cstring>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace {

Window find(Display* display, Window root, const char* title) {
  char* name = nullptr;
  if (XFetchName(display, root, &name) && name) {
    const bool same = std::strncmp(name, title, std::strlen(title)) == 0;
    XFree(name);
    if (same) return root;
  }
  Window parent = 0, rootReturn = 0;
  Window* children = nullptr;
  unsigned count = 0;
  Window found = 0;
  if (XQueryTree(display, root, &rootReturn, &parent, &children, &count)) {
    for (unsigned i = 0; i < count && !found; ++i) found = find(display, children[i], title);
    if (children) XFree(children);
  }
  return found;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: x_close TITLE\n");
    return 2;
  }
  Display* display = XOpenDisplay(nullptr);
  if (!display) {
    std::fprintf(stderr, "x_close: no display\n");
    return 1;
  }
  const Window window = find(display, DefaultRootWindow(display), argv[1]);
  if (!window) {
    std::fprintf(stderr, "x_close: no window whose title begins '%s'\n", argv[1]);
    XCloseDisplay(display);
    return 1;
  }
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = window;
  event.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
  event.xclient.format = 32;
  event.xclient.data.l[0] = long(XInternAtom(display, "WM_DELETE_WINDOW", False));
  event.xclient.data.l[1] = CurrentTime;
  XSendEvent(display, window, False, NoEventMask, &event);
  XFlush(display);
  XCloseDisplay(display);
  return 0;
}
