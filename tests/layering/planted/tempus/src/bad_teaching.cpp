#include <tempus/teaching/box_overlay.h>
