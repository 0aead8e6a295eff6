// libFuzzer target: the campaign loader (campaign/campaign: parse_campaign, as `hscell campaign
// FILE.toml` reads it), for no scale and for the scale "quick". parse_campaign expands every
// case and builds its scene (base scene file, [set], sweep point, seed) and checks it.
//
// The campaign "file" lives in a private temporary folder that holds a base scene
// (`base = "base.toml"`), a scene with a bad value (`bad.toml`) and a campaign to include
// (`include = ["part.toml"]`), so that those paths are reached too.
//
// Invariants beyond "InputError or success": a campaign that loads expands to cases whose
// folders are distinct, and each case's scene text loads as a scene.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "campaign/campaign.hpp"
#include "common/input_error.hpp"
#include "dem/io/scene_toml.hpp"
#include "fuzz_common.hpp"

using namespace hscell;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kFuzzMaxCases = 300;

void write(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << text;
}

const fs::path& folder() {
  static const fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "hscell_fuzz_campaign_XXXXXX").string();
    if (!::mkdtemp(t.data())) std::abort();
    fs::path d(t);
    write(d / "base.toml", "protocol = \"pour\"\n[pour]\ngrains = 100\nbatch = 50\n[cell]\nlength = 30.0\nheight = 20.0\n");
    write(d / "bad.toml", "[contact]\nkn = -1.0\n");
    write(d / "part.toml",
          "name = \"part\"\nbase = \"base.toml\"\nseeds = 2\n[[sweep]]\n\"wall.mu\" = [0.1, 0.3]\n"
          "[scale.quick]\nseeds = 1\n");
    return d;
  }();
  return dir;
}

void check(const campaign::CampaignSpec& spec) {
  for (const campaign::CampaignSpec& part : spec.parts) check(part);
  if (!spec.parts.empty()) return;
  const std::vector<campaign::CaseSpec> cases = campaign::expand(spec);
  std::set<std::string> folders;
  for (const campaign::CaseSpec& c : cases) {
    if (!folders.insert(c.folder).second) fuzz::fail("fuzz_campaign", "two cases share the folder " + c.folder);
    const std::string text = campaign::case_scene_text(spec, c);
    try {
      (void)dem::load_scene_text(text, c.folder + "/scene.toml");
    } catch (const InputError& e) {
      fuzz::fail("fuzz_campaign", "case " + c.folder + ": its scene text does not load: " + e.what());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > fuzz::kMaxInput) return -1;
  const std::string text = fuzz::as_text(data, size);
  for (const char* scale : {"", "quick"}) {
    campaign::CampaignSpec spec;
    try {
      // Loading is linear in the cases (each builds its scene); a few hundred exercise every
      // path, and 100 000 (the real limit) would take minutes under the sanitizers.
      spec = campaign::parse_campaign(text, folder() / "fuzz.toml", scale, kFuzzMaxCases);
    } catch (const InputError&) {
      continue;  // refused, with a message: the normal outcome for bad input
    }
    check(spec);
  }
  return 0;
}
