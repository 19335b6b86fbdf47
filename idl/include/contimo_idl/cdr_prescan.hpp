#pragma once
//! A pre-scan of a CDR payload before Fast CDR decodes it, so that a short sample cannot make the reader allocate
//! far more than its own size.
//!
//! Why: Fast CDR 1.0.26's deserialize(std::vector<T>&) checks only that as many *bytes* remain as the sequence
//! claims *elements*, then resize()s the vector (allocating and zeroing n * sizeof(T)) before it decodes any
//! element. A 1 MB Reply claiming 10^6 kinetostatic sections made a client peak at 593 MB (tests/fuzz/README.md,
//! "Found" 3). The scan walks the sample's fields in the IDL's order (idl/contimo.idl), with Fast CDR's
//! alignment, and for every sequence checks that the claimed count times the element's smallest wire size fits
//! in the bytes that remain; elements are then walked too, so every nested length is checked against what
//! really follows. A sample that passes costs at most sizeof(T) / (smallest wire size of T) bytes of vectors per
//! byte of payload and nesting level: a small constant (8 at worst, a std::string per 4-byte empty string).
//!
//! What the scan does not do: check values (booleans, enums: Fast CDR does, the guard catches it) or the IDL's
//! sequence bounds (a request past them must reach wire::validate and be answered invalid_request). It refuses
//! only payloads that Fast CDR would fail on as well (a field past the end), just before instead of after the
//! allocation. The wire format is unchanged.

#include <cstddef>
#include <cstdint>
#include <optional>

namespace contimo::idl::prescan {

//! The bytes the sample's fields occupy after the 4-byte encapsulation header, or nullopt when the header is not
//! (PL_)CDR_BE/LE as Fast CDR reads it, a field runs past `length`, or a sequence claims more elements than the
//! rest could hold. Trailing bytes after the last field are allowed (as Fast CDR allows them).
std::optional<std::size_t> request(const std::uint8_t* data, std::size_t length);
std::optional<std::size_t> reply(const std::uint8_t* data, std::size_t length);
std::optional<std::size_t> status(const std::uint8_t* data, std::size_t length);
//! contimo::srv::dds_::Ik_Request_ (idl/ros2/contimo_ros2.idl), contimod --ros2.
std::optional<std::size_t> ros2_ik_request(const std::uint8_t* data, std::size_t length);

}  // namespace contimo::idl::prescan
