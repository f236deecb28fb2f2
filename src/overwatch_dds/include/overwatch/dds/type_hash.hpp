#pragma once
// ROS 2 Jazzy's endpoint type hashes (REP-2011) in DDS USER_DATA: every writer and reader
// announces "typehash=RIHS01_<64 lowercase hex>;" (81 bytes, no NUL) in its DCPSPublication /
// DCPSSubscription, as rmw_dds_common writes it; Jazzy's rmw_cyclonedds_cpp warns about a
// remote endpoint without one. The hashes themselves are generated from idl/ by overwatch_idlgen
// (Ros2Msg<T>::kTypeHash, Binding<T>::kRos2TypeHash); docs/ros2.md says how to check them.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace overwatch::dds {

// rmw_dds_common/msg/ParticipantEntitiesInfo (ros_discovery_info) in Iron and Jazzy (Gid
// uint8[16]); its type is hand-coded in ros_graph.cpp, not generated, so its hash is stated
// here. overwatch_idlgen's emitter test computes the same value from the Jazzy .msg layout.
inline constexpr const char* kParticipantEntitiesInfoTypeHash =
    "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e";

// "RIHS01_" + 64 lowercase hex digits, what rosidl_parse_type_hash_string accepts.
bool IsRihs01(std::string_view type_hash);

// "typehash=<type_hash>;"; empty for an empty type_hash (no USER_DATA, as rmw for version 0).
// Throws std::invalid_argument for anything else that is not IsRihs01.
std::vector<std::uint8_t> TypeHashUserData(std::string_view type_hash);

// The type hash in an endpoint's USER_DATA, parsed as rmw's parse_key_value does: a sequence of
// "key=value;" with alphanumeric keys (trailing NULs allowed after the last ';'); any malformed
// byte spoils the whole map. nullopt when there is no "typehash" key, the map is malformed or
// the value is not IsRihs01 (ros2cli then prints "INVALID").
std::optional<std::string> TypeHashOf(const std::vector<std::uint8_t>& user_data);

}  // namespace overwatch::dds
