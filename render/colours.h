// The palette of every image efsim draws, as named constants, so tests can
// check pixels by colour and the README can document what each colour means.
// Top faces of boxes (what the top-down view shows) use exactly these values;
// side faces are darker shades.
#pragma once
#include "render/image.h"

namespace efsim::render::colours {

inline constexpr Rgba background{46, 94, 52, 255};    // grass / ground
inline constexpr Rgba sky{150, 190, 230, 255};           // chase view above the horizon
inline constexpr Rgba road{78, 78, 82, 255};          // lane surface
inline constexpr Rgba lane_edge{200, 200, 200, 255};  // lane edge markings
inline constexpr Rgba stop_line{250, 250, 250, 255};
inline constexpr Rgba junction{240, 200, 40, 255};    // junction box outline

inline constexpr Rgba ego{30, 110, 255, 255};
inline constexpr Rgba rival_cautious{60, 200, 120, 255};
inline constexpr Rgba rival_normal{250, 150, 30, 255};
inline constexpr Rgba rival_aggressive{220, 30, 40, 255};
inline constexpr Rgba rival_unknown{200, 120, 200, 255};  // behavior not given (-1)
inline constexpr Rgba parked_car{150, 150, 150, 255};
inline constexpr Rgba building{150, 105, 75, 255};

// Rings around bodies: the ego is ringed white inside black (and drawn over
// everything); rivals the ego perceives this step are ringed white.
inline constexpr Rgba ego_ring_inner{255, 255, 255, 255};
inline constexpr Rgba ego_ring_outer{0, 0, 0, 255};
inline constexpr Rgba perceived_ring{255, 255, 255, 255};
inline constexpr Rgba leader_shadow{0, 0, 0, 255};  // under badge leader lines

inline constexpr Rgba ray_clear{0, 230, 0, 255};
inline constexpr Rgba ray_blocked{255, 0, 0, 255};
inline constexpr Rgba route{0, 230, 230, 255};

// Actions (policy maps, badges, timelines): stop red, edge amber, go green.
inline constexpr Rgba action_stop{215, 48, 39, 255};
inline constexpr Rgba action_edge{252, 174, 40, 255};
inline constexpr Rgba action_go{26, 152, 80, 255};

inline constexpr Rgba text{255, 255, 255, 255};
inline constexpr Rgba text_dark{20, 20, 20, 255};
inline constexpr Rgba label_background{0, 0, 0, 170};

inline constexpr Rgba for_action(int action) {
  return action == 0 ? action_stop : action == 1 ? action_edge : action_go;
}
inline constexpr Rgba for_behavior(int behavior) {
  return behavior == 0   ? rival_cautious
         : behavior == 1 ? rival_normal
         : behavior == 2 ? rival_aggressive
                         : rival_unknown;
}

}  // namespace efsim::render::colours
