#include <grinnell/protocol/word.h>
