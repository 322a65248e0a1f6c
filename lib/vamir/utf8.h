#pragma once
// Names read from files: material names must be valid UTF-8 (every JSON output carries them, and
// JSON text is UTF-8, RFC 8259 section 8.1) and non-empty (the writers refuse "" as a name).
#include <string>
#include <string_view>

namespace vamir {

/// True when `text` is well-formed UTF-8 (RFC 3629 section 4: no overlong forms, no surrogates,
/// nothing above U+10FFFF).
bool is_valid_utf8(std::string_view text);

/// Checks a material name read from `source`; `what` says where it was ("material name of array
/// 3", "the name of phase 'water'").
/// \throw InputError "`source`: `what` is not valid UTF-8" or "... is empty".
void check_material_name(std::string_view name, const std::string& source, const std::string& what);

}  // namespace vamir
