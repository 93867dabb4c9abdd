#include "vehicle/ackermann.hpp"

#include "common/math_double.hpp"
#include "vehicle/ackermann_impl.hpp"

namespace kingpin::host {

template std::optional<double> ackermann_pct(const double&, const double&, const double&,
                                             const double&);

}  // namespace kingpin::host
