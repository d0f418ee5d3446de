#include <grinnell/device/device.h>
