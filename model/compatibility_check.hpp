#pragma once
// Advice on an instance's `compatibility` table (docs/formats.md
// "compatibility"). The table may list task types that no task of the
// instance has: one fleet's table serves many task sets (docs/spec.md §1), so
// that is no error. A listed type that is used by no task but lies within a
// small edit distance of a type that tasks do use is most likely a
// misspelling (a "rescu" that silently disables every rescue task for that
// agent type), which deserves a warning.

#include <string>
#include <vector>

#include "model/problem.hpp"

namespace teamtask {

/// Case-insensitive optimal-string-alignment distance (insertions,
/// deletions, substitutions and adjacent transpositions of bytes).
int edit_distance(const std::string& a, const std::string& b);

/// Does `listed` look like a misspelling of `used`? Equal ignoring case, or
/// at edit distance 1 (names of at most 4 characters) or 2 (longer names),
/// and less than half the longer name.
bool looks_like_misspelling(const std::string& listed, const std::string& used);

/// One warning per listed task type that no task has and that looks like a
/// misspelling of a type some task has, in the table's order, e.g.
/// `compatibility.car[1]: task type "rescu" is used by no task; did you mean "rescue"?`.
/// Unused types that look like no used type give no warning.
std::vector<std::string> compatibility_warnings(const Problem& problem);

}  // namespace teamtask
