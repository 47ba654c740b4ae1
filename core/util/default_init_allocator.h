#pragma once
// An allocator whose value-less construct() default-initialises, so that
// vector::resize(n) of a trivial type leaves the new elements unwritten
// instead of zeroing them. For buffers that are written in full right after
// they grow (a tile decoded from the wire, a chunk packed for a file): the
// zeros would be a second pass over every byte, for nothing.
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace reyes {

template <typename T, typename Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
  using Traits = std::allocator_traits<Base>;

 public:
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };

  using Base::Base;
  DefaultInitAllocator() = default;
  template <typename U, typename B>
  DefaultInitAllocator(const DefaultInitAllocator<U, B>& other) noexcept : Base(other) {}

  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
  }
};

// A vector whose resize() does not zero what it adds; assign(n, value) and
// resize(n, value) still write value.
template <typename T>
using UninitializedVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace reyes
