#pragma once
//! Heap allocations counted by a replaced global operator new (link the `contimo_test_allocations` object
//! library, which holds the replacement). Used to prove that a solve does not touch the heap.

namespace contimo::test {

//! operator new calls since the process started (all threads).
long allocation_count();

//! Allocations made while `f` runs (run it on one thread only for an exact figure).
template <class F>
long allocations_of(F&& f) {
  const long before = allocation_count();
  f();
  return allocation_count() - before;
}

}  // namespace contimo::test
