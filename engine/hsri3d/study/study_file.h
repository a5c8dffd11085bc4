#pragma once
// The study file (YAML, docs/studies.md): its reader, which checks everything it can before a
// single run is made: keys, the base, parameter paths against the base, units, designs,
// responses against the channel catalogue and the injury criteria.

#include <string>

#include "hsri3d/study/study.h"

namespace hsri3d::study {

// The first key of every study file and its version.
inline constexpr const char* kStudyKey = "hsri3d_study";
inline constexpr int kStudyVersion = 1;

// Reads and checks a study file; throws StudyError naming the file's line and key.
Study read_study_file(const std::string& path);
// The same from text; `path` names it in messages and the base is resolved against its folder.
Study read_study_text(const std::string& text, const std::string& path);

}  // namespace hsri3d::study
