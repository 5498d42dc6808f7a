# The scene model: parameter specs, the TOML scene parser and validator, and the generated
# scene reference. fvm/fvm_params.cpp (the [fvm] section, owned by the FVM module) is built from
# here because the FVM room's CMakeLists.txt belongs to the FVM engineers.
target_sources(blast_sim PRIVATE
  scene.cpp
  param_spec.cpp
  scene_sections.cpp
  section_io.cpp
  scene_overrides.cpp
  scene_parser.cpp
  quadrant_rules.cpp
  scene_resolved.cpp
  scene_help.cpp
  render_params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../fvm/fvm_params.cpp)
