#include "vehicle/axle_roll_centre.hpp"

#include "common/math_double.hpp"
#include "vehicle/axle_roll_centre_impl.hpp"

namespace kingpin::host {

template AxleRollCentre axle_roll_centre(const AxleModel&, const Characteristics<double>&,
                                         const Characteristics<double>&, const GroundFrame&,
                                         const double&);

}  // namespace kingpin::host
