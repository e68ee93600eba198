// The palette of every image efsim draws, as named constants, so tests can
// check pixels by colour and the README can document what each colour means.
//
// One meaning per colour, colour-blind safe: the seven chromatic colours of
// Okabe & Ito ("Color Universal Design", 2008), which stay distinct under
// protanopia, deuteranopia and tritanopia, each used for exactly one thing:
//   blue #0072B2 ego · sky blue #56B4E9 cautious rival · orange #E69F00
//   normal rival · reddish purple #CC79A7 aggressive rival · vermillion
//   #D55E00 stop · yellow #F0E442 edge · bluish green #009E73 go.
// Everything else is a neutral (ground, road, markings, occluders, rings,
// rays, the hidden region, text), so no chromatic colour means two things.
// Top faces of boxes (what the top-down view shows) use exactly these values;
// side faces are darker shades.
#pragma once
#include "render/image.h"

namespace efsim::render::colours {

// --- Okabe–Ito, one meaning each -------------------------------------------
inline constexpr Rgba ego{0, 114, 178, 255};                // blue
inline constexpr Rgba rival_cautious{86, 180, 233, 255};    // sky blue
inline constexpr Rgba rival_normal{230, 159, 0, 255};       // orange
inline constexpr Rgba rival_aggressive{204, 121, 167, 255}; // reddish purple
inline constexpr Rgba action_stop{213, 94, 0, 255};         // vermillion
inline constexpr Rgba action_edge{240, 228, 66, 255};       // yellow
inline constexpr Rgba action_go{0, 158, 115, 255};          // bluish green

// --- Neutrals ---------------------------------------------------------------
inline constexpr Rgba background{222, 219, 208, 255};  // ground: light warm grey (prints well)
inline constexpr Rgba sky{236, 240, 244, 255};         // chase view above the horizon
inline constexpr Rgba road{128, 128, 128, 255};        // lane surface
inline constexpr Rgba lane_edge{250, 250, 250, 255};   // lane edge markings
inline constexpr Rgba stop_line{255, 255, 255, 255};
inline constexpr Rgba junction{40, 40, 40, 255};       // junction box outline (dark, thin)
inline constexpr Rgba rival_unknown{175, 175, 175, 255};  // behavior not given (-1)
inline constexpr Rgba parked_car{96, 96, 96, 255};
inline constexpr Rgba building{64, 64, 64, 255};
// Buildings in the chase view: a lighter neutral, so the shaded walls show
// their shape (the dark top-down grey makes every wall one black mass).
inline constexpr Rgba building_chase{150, 146, 140, 255};

// Rings around bodies: the ego is ringed white inside black (and drawn over
// everything); rivals the ego perceives this step are ringed white.
inline constexpr Rgba ego_ring_inner{255, 255, 255, 255};
inline constexpr Rgba ego_ring_outer{0, 0, 0, 255};
inline constexpr Rgba perceived_ring{255, 255, 255, 255};
inline constexpr Rgba leader_shadow{0, 0, 0, 255};  // under badge leader lines

// Sight: clear rays thin white; blocked rays black up to their hit point and
// faded (ray_blocked_beyond, translucent) from there to the sample they aimed at.
inline constexpr Rgba ray_clear{255, 255, 255, 255};
inline constexpr Rgba ray_blocked{0, 0, 0, 255};
inline constexpr Rgba ray_blocked_beyond{0, 0, 0, 80};
// The region hidden from the ego's eye (shadows of occluders cast from the
// eye): black at this alpha over whatever lies there, drawn once per pixel
// however many shadows overlap. hidden_over() gives the resulting colour.
inline constexpr Rgba hidden{0, 0, 0, 90};
// Road sample points the eye cannot see: small black squares ringed white.
inline constexpr Rgba hidden_point{0, 0, 0, 255};
inline constexpr Rgba route{255, 255, 255, 255};  // the ego's route: a white dashed line

inline constexpr Rgba collision{0, 0, 0, 255};  // the collision marker (a black-and-white star)

inline constexpr Rgba text{255, 255, 255, 255};
inline constexpr Rgba text_dark{20, 20, 20, 255};
inline constexpr Rgba label_background{0, 0, 0, 180};
inline constexpr Rgba panel{32, 32, 32, 255};  // header and legend strips around the scene
inline constexpr Rgba unknown_action{120, 120, 120, 255};  // a badge whose action is none of stop/edge/go

// --- Chart series: the report's methods ------------------------------------
// Not chromatic: every Okabe–Ito colour above already means something (the
// report's policy maps and action timelines use the action colours in the
// same sense as the frames). Methods differ by ink and marker shape
// (report.cpp: method_style); ours are solid lines, the paper's CARLA
// numbers dashed in the same ink and shape; Explicit training is a band.
inline constexpr Rgba series_black{0, 0, 0, 255};
inline constexpr Rgba series_grey{110, 110, 110, 255};
inline constexpr Rgba series_band{150, 150, 150, 255};  // drawn at 18 % opacity

// What `base` looks like under the hidden-region shade (alpha-over black).
inline constexpr Rgba hidden_over(Rgba base) {
  const auto k = [](std::uint8_t v) { return static_cast<std::uint8_t>(v * (255 - hidden.a) / 255); };
  return {k(base.r), k(base.g), k(base.b), base.a};
}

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
