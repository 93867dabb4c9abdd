#include "vehicle/anti_geometry.hpp"

#include "common/math_double.hpp"
#include "vehicle/anti_geometry_impl.hpp"

namespace kingpin::host {

template std::optional<double> side_anti_pct(const CornerModel&, const Characteristics<double>&,
                                             Axle, Mount, const double&, const VehicleData&,
                                             const GroundFrame&);
template std::optional<double> axle_anti_pct(const AxleModel&, const Characteristics<double>&,
                                             const Characteristics<double>&, Axle, Mount,
                                             const double&, const VehicleData&, const GroundFrame&);

}  // namespace kingpin::host
