// Solutions of generated scenes pass the independent checker, not only rrsim's own test.

#include "rrsim/export/atomic_file.hpp"
#include "rrsim/export/scene_writer.hpp"
#include "rrsim/export/solutions_json.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/scene_generator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace rrsim {
namespace {

TEST(GeneratedScenes, SolutionsPassRrcheck) {
  if (std::system("/usr/bin/python3 -c 'import yaml' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3 with PyYAML";
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "rrsim_generated_rrcheck";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  int solved = 0;
  for (std::uint64_t seed = 100; seed < 112; ++seed) {
    const GeneratedScene generated = generate_feasible_scene(seed);
    const std::filesystem::path scene_file = folder / ("scene" + std::to_string(seed) + ".yaml");
    const std::filesystem::path solutions_file = folder / ("solutions" + std::to_string(seed) + ".json");
    write_scene(scene_file, generated.scene);
    const IkResult result = solve_ik(generated.scene, {.all = true, .max_candidates = 8});
    if (result.solutions.empty()) continue;
    ++solved;
    write_file_atomically(solutions_file, solutions_json(generated.scene, result));
    const std::string command = "/usr/bin/python3 " RRSIM_SHARED_DIR "/tools/rrcheck.py " + scene_file.string() +
                                " --solutions " + solutions_file.string() + " > /dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << "seed " << seed << ": rrcheck rejects " << solutions_file;
  }
  EXPECT_GE(solved, 11);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace rrsim
