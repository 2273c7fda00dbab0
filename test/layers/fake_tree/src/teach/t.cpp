#include "vmnav/teach/t.h"

#include "core/option_errors_internal.h"
#include "vmnav/memory/visual_memory.h"
  #  include "vmnav/navigate/goal.h"
