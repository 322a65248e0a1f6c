#pragma once
// The parts of a .vdb file that OpenVDB reads before any voxel, checked against the file's size
// before OpenVDB reads them: OpenVDB allocates what a length field declares (a string of up to
// 4 GiB, a delayed-load table of up to 2^32 entries) before it reads the bytes, so a corrupted
// length would cost that much memory before the read fails.
#include <string>
#include <string_view>

namespace vamir::levelset::detail {

/// Walks the file header, the file's metadata, every grid descriptor and each grid's metadata and
/// transform type (OpenVDB 10's layout, io/Archive.cc: format versions 211-224), and checks that
/// every declared length lies within the file, that fixed-size metadata declare their own size
/// and that a delayed-load table has no more entries than the file has bytes (every leaf it
/// describes takes at least one). Grids after the first are reached only in files with grid
/// offsets (written by io::File; io::Stream's files have none, and their first grid's voxels,
/// whose length is not declared, come before the second descriptor). The voxels themselves are
/// not checked: their buffers are read, not allocated, by the declared sizes.
/// \pre `bytes` starts with a VDB header of a supported version (check_header).
/// \throw InputError "PATH: the VDB file is corrupt: <part> declares N bytes, past the end of the
///        file (M bytes)" and the like.
void check_vdb_structure(std::string_view bytes, const std::string& path);

}  // namespace vamir::levelset::detail
