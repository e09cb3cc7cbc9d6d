#pragma once
// The heap allocation counter of the tests that check a step allocates nothing (contact evaluation on the CPU
// and the GPU, function evaluation). Linking AllocationCounter.cpp (the kneesim_allocation_counter object
// library) replaces every replaceable global operator new of the test executable (plain, array, nothrow,
// aligned, aligned nothrow; and the matching deletes); they count, from every thread, while an AllocationScope
// is open.
//
//   kneesim::test::AllocationScope scope;
//   step();
//   CHECK(scope.count() == 0);
//
// Under AddressSanitizer (which owns operator new) nothing is replaced: counts stay 0 and
// allocationCountingWorks() is false.
namespace kneesim::test {

bool allocationCountingWorks();

// Counts the allocations made while it lives. One at a time (not nested).
class AllocationScope {
 public:
  AllocationScope();
  ~AllocationScope();
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  long count() const;  // allocations since construction
};

}  // namespace kneesim::test
