#pragma once
#include "vmnav/core/planar_pose.h"
#include "vmnav/control/steering_law.h"
#include "vmnav/tracking/correspondences.h"
