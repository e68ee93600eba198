// Cassandra's Tiger problem (γ 0.95) as `.pomdp` text, for the CLI tests of
// the model commands and the solvers (they must not need ../shared).
#pragma once

namespace efsim::test {

inline constexpr const char* kTigerPomdp = R"(discount: 0.95
values: reward
states: tiger-left tiger-right
actions: listen open-left open-right
observations: obs-left obs-right
T: listen identity
T: open-left uniform
T: open-right uniform
O: listen
0.85 0.15
0.15 0.85
O: open-left uniform
O: open-right uniform
R: listen : * : * : * -1
R: open-left : tiger-left : * : * -100
R: open-left : tiger-right : * : * 10
R: open-right : tiger-left : * : * 10
R: open-right : tiger-right : * : * -100
)";

}  // namespace efsim::test
