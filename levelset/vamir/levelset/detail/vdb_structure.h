#pragma once
// A .vdb file's structure, checked against the file's size before OpenVDB reads it: OpenVDB
// allocates what a length field declares (a string of up to 4 GiB, a delayed-load table of up to
// 2^32 entries, a compressed block of up to 2^63 bytes) before it reads the bytes, so a corrupted
// length would cost that much memory, or crash it, before the read fails.
#include <string>
#include <string_view>

namespace vamir::levelset::detail {

/// Walks the whole file as OpenVDB 10's io::Stream reads it (io/Archive.cc, GridDescriptor.cc,
/// MetaMap.cc, tree/RootNode.h, InternalNode.h, LeafNode.h, io/Compression.h; format versions
/// 222-224): header, file metadata, each grid's descriptor, metadata, transform, tree topology
/// and leaf buffers. Every declared length must lie within the file, fixed-size metadata must
/// declare their own size, a delayed-load table may have no more entries than the file has bytes
/// (every leaf it describes takes at least one), and a raw block of values must be exactly the
/// node's size (OpenVDB reads it into the node before comparing). Trees of plain values only
/// (float, double, int32, int64, vec3s, vec3d, vec3i; Tree_*_5_4_3) and axis-aligned transforms.
/// \pre `bytes` starts with a VDB header of a supported version (check_header).
/// \throw InputError "PATH: the VDB file is corrupt: <part> declares N bytes, past the end of the
///        file (M bytes)" and the like.
void check_vdb_structure(std::string_view bytes, const std::string& path);

}  // namespace vamir::levelset::detail
