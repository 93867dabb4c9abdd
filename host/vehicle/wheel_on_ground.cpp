#include "vehicle/wheel_on_ground.hpp"

#include "common/math_double.hpp"
#include "vehicle/wheel_on_ground_impl.hpp"

namespace kingpin::host {

template CornerGround corner_ground(const CornerModel&, const GroundFrame&);
template Vec3<double> ground_contact_point(const Linkage<double>&, const Pose<double>&,
                                           const Vec3<double>&);
template double ground_height(const CornerModel&, const Vec3<double>&, const Vec3<double>&);
template bool ground_height_rate(const Linkage<double>&, const Pose<double>&, const double&,
                                 const Vec3<double>&, double&);
template Characteristics<double> ground_characteristics(const Linkage<double>&, const Pose<double>&,
                                                        const Target<double>&, const CornerGround&);

}  // namespace kingpin::host
