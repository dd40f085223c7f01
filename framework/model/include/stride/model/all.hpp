#pragma once
/// \file
/// The whole model room: include this to use stride_model.

#include "stride/model/center_of_mass.hpp"
#include "stride/model/configuration.hpp"
#include "stride/model/cycle_terms.hpp"
#include "stride/model/data.hpp"
#include "stride/model/dynamics.hpp"
#include "stride/model/kinematics.hpp"
#include "stride/model/model.hpp"
#include "stride/model/spatial.hpp"
#include "stride/model/urdf.hpp"
