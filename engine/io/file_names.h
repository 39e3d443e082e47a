// Pieces of file names: the extension that picks a format, and the folder relative paths resolve against.
#pragma once
#include <string>

namespace hairshade {

// The extension with its dot, lowercased (".exr" for "Map.EXR"); "" when there is none.
std::string lower_extension(const std::string& path);

// The folder of a path ("." for a bare file name), for resolving names relative to a file.
std::string directory_of(const std::string& path);

} // namespace hairshade
