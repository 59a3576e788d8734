// The numeric reference of eomgen: everything in one include.
#pragma once

#include "eomgen/aba.hpp"
#include "eomgen/closed_form.hpp"
#include "eomgen/coriolis.hpp"
#include "eomgen/crba.hpp"
#include "eomgen/frames.hpp"
#include "eomgen/kinematics.hpp"
#include "eomgen/model.hpp"
#include "eomgen/regressor.hpp"
#include "eomgen/rnea.hpp"
#include "eomgen/spatial.hpp"
