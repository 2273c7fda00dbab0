#pragma once
#include "vmnav/core/error.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/camera/b.h"
// #include "vmnav/sim/world.h" (a comment, not an include)
#include <vector>
