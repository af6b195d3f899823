// Double intervals with outward rounding on Boost.Interval, for the certified bounds computed
// in hardware floating point (the Bellman residual of a double Q).
#pragma once
#include <boost/numeric/interval.hpp>

namespace ttql {

namespace interval_policy = boost::numeric::interval_lib;

// rounded_arith_opp: every operation rounds outward under the one mode "upward" (the lower
// end by negation), so a block of operations costs one mode switch. save_state_nothing:
// the operations do not switch it themselves; DoubleIntervalScope does, for a whole block.
using DoubleInterval = boost::numeric::interval<
    double, interval_policy::policies<interval_policy::save_state_nothing<interval_policy::rounded_arith_opp<double>>,
                                      interval_policy::checking_base<double>>>;

// While alive, the FPU rounds upward as DoubleInterval needs (Boost's save_state: the mode
// is saved on entry and restored on exit). Every DoubleInterval operation must run inside one.
using DoubleIntervalScope = interval_policy::save_state<interval_policy::rounded_arith_opp<double>>;

}  // namespace ttql
