// Editor scripts (`hairshade edit --script FILE`): a JSON list of actions, read and checked before the window opens.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hairshade {

// One action: an object with exactly one action key and that action's options, e.g.
//   {"set": "eta=1.6"}                        a parameter or a scene key, as `render --set`
//   {"orbit": [yaw_deg, pitch_deg]}           turn the camera;  {"zoom": 1.25} (> 1 moves away)
//   {"pan": [dx, dy]}  window pixels;         {"frame": true}  frame the hair again
//   {"shadows": true}                         self-shadowing on or off (waits for it)
//   {"view": "shaded"|"R"|"TT"|"TRT"|"transmittance"|"error"|"multiple scattering"}
//   {"method": "xu"|"table"|"reference"|"directional"|"kajiya-kay"}
//   {"lobe": "R"|"TT"|"TRT", "on": false, "gain": 1.0}   ("on" and "gain" each optional)
//   {"exposure": stops}   {"melanin": [eumelanin, pheomelanin]}
//   {"lights": N}                             refit N SRBF lights (waits for the fit)
//   {"env": "map.exr"}  {"env_rotation": degrees}
//   {"hair": "procedural:curly" | "file.hair"}
//   {"paint": [[x, y], ...], "radius": px, "sigma_a_scale": [r, g, b], "beta_R_scale": s, "strength": 1}
//       a stroke through window pixels; sigma_a_scale and/or beta_R_scale say what it paints
//   {"undo": n}  {"redo": n}                  n steps (true: one)
//   {"save_preset": "p.json"}  {"load_preset": "p.json"}
//   {"screenshot": "out.png"|"out.exr", "size": [w, h]}   offscreen, without the panel (size: the viewport's)
//   {"window_screenshot": "out.png"}          the whole window, panel included (the default framebuffer)
//   {"wait": frames}   {"wait_ms": ms} (the window keeps taking input meanwhile)   {"panel": true|false}   {"viewport_scale": 0.05 .. 1}   {"report": "label"}
//       (report prints the status line and, for the last edit, first_frame_ms (edit -> its coarse first
//       frame on screen), refined_ms (edit -> the refined frame), ui_frame_max_ms while it refined, and
//       ui_frame_after_first_max_ms, the same without the frame that showed the first frame)
//   {"refinement": {"items_per_step": 1, "bands": 4, "steps_per_frame": 1}} | "auto"
//       the progressive frame's steps (tests, measurements); "auto": by the measured cost and time budget
// Relative paths are relative to the script's folder.
struct ScriptAction {
    size_t number = 0;            // 1-based position in the file
    std::string name;             // the action key
    nlohmann::json spec;          // the whole object
    std::string describe() const; // "action 3 (paint)"
};

struct Script {
    std::string path;
    std::string dir;
    std::vector<ScriptAction> actions;
    std::string resolve(const std::string& relative) const; // against dir
};

// Reads and checks every action (names, option names, value types and ranges); throws InputError naming
// the file, the action and the problem.
Script load_script(const std::string& path);

} // namespace hairshade
