// libFuzzer target: the scene loader (dem/io/scene_toml: load_scene_text) and the checks that
// run before anything else (dem/scene_check: validate_scene), as `hscell run SCENE.toml` does.
//
// Invariants beyond "InputError or success":
//   - every scene that loads is written back by scene_to_toml as text that loads again, to the
//     same scene (the run folder's scene.toml "runs again to the same result", README);
//   - validate_scene either throws InputError or returns warnings, and so does the cost check
//     that follows it in `hscell run` (dem/run_cost: check_run_cost), with and without --force.
// particles.from is not opened here (that is fuzz_lammps).
#include "common/input_error.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/run_cost.hpp"
#include "dem/scene_check.hpp"
#include "fuzz_common.hpp"

using namespace hscell;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > fuzz::kMaxInput) return -1;
  const std::string text = fuzz::as_text(data, size);
  dem::Scene scene;
  try {
    scene = dem::load_scene_text(text, "fuzz.toml");
  } catch (const InputError&) {
    return 0;  // refused, with a message: the normal outcome for bad input
  }

  // The resolved scene reads back to itself.
  const std::string resolved = dem::scene_to_toml(scene);
  dem::Scene again;
  try {
    again = dem::load_scene_text(resolved, "resolved.toml");
  } catch (const InputError& e) {
    fuzz::fail("fuzz_scene", std::string("scene_to_toml wrote a scene that does not load: ") + e.what() + "\n" + resolved);
  }
  if (dem::scene_to_toml(again) != resolved)
    fuzz::fail("fuzz_scene", "scene_to_toml(load(scene_to_toml(s))) differs from scene_to_toml(s):\n" + resolved);

  try {
    (void)dem::validate_scene(scene);
  } catch (const InputError&) {
    return 0;
  }
  for (bool force : {false, true}) {
    try {
      dem::check_run_cost(scene, 0, force);
    } catch (const InputError&) {
    }
  }
  return 0;
}
