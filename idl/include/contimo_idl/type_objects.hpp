#pragma once
//! Registers the contimo type objects with Fast DDS (needed before creating a content filter or
//! evaluating one on the writer side). Idempotent and thread-safe.

namespace contimo::idl {
void register_type_objects();
}
