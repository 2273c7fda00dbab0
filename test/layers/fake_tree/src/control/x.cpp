#include "vmnav/control/x.h"
#include "vmnav/robot/drive.h"
#include "vmnav/geometry/planar_state.h"
