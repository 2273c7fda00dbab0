#include "vmnav/core/error.h"
#include "tracking/patch_align_internal.h"
