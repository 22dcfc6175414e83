/*
 * graspspan.hpp: header-only C++17 wrapper of graspspan.h.
 *
 * No exceptions, no allocation: every call returns a [[nodiscard]]
 * graspspan::Result<T> holding the C status and, when the status is
 * GRASPSPAN_STATUS_OK, the value. The shared structs are the C ones
 * (graspspan::Grasp is graspspan_grasp, ...), so arrays pass straight
 * through. Batches take a graspspan::Span<T>, a pointer-and-size view
 * (std::span is C++20).
 */
#ifndef GRASPSPAN_HPP
#define GRASPSPAN_HPP

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "graspspan.h"

namespace graspspan {

/** A 3-vector (position, normal or certificate direction). */
using Vec3 = graspspan_vec3;
/** A contact: position, inward normal (any non-zero length), friction mu >= 0. */
using Contact = graspspan_contact;
/** Four contacts. */
using Grasp = graspspan_grasp;
/** The five filter verdicts and their certificates. */
using Report = graspspan_report;
/** The complete test's answer and its wrench certificate. */
using Closure = graspspan_closure;
/** A status code (GRASPSPAN_STATUS_OK on success). */
using Status = graspspan_status;

// The C++ compiler must lay the shared structs out as the Rust library does.
static_assert(sizeof(Vec3) == 12 && alignof(Vec3) == 4, "graspspan_vec3 layout");
static_assert(sizeof(Contact) == 28 && alignof(Contact) == 4, "graspspan_contact layout");
static_assert(offsetof(Contact, normal) == 12 && offsetof(Contact, mu) == 24,
              "graspspan_contact field offsets");
static_assert(sizeof(Grasp) == 112 && alignof(Grasp) == 4, "graspspan_grasp layout");
static_assert(sizeof(Report) == 68 && alignof(Report) == 4, "graspspan_report layout");
static_assert(offsetof(Report, torques_span) == 1 && offsetof(Report, passes) == 5 &&
                  offsetof(Report, force_certificate) == 8 &&
                  offsetof(Report, torque_certificates) == 20,
              "graspspan_report field offsets");
static_assert(sizeof(Closure) == 40 && alignof(Closure) == 4, "graspspan_closure layout");
static_assert(offsetof(Closure, certificate_force) == 4 &&
                  offsetof(Closure, certificate_torque) == 16 &&
                  offsetof(Closure, certificate_origin) == 28,
              "graspspan_closure field offsets");
static_assert(sizeof(Status) == 4, "graspspan_status is 32 bits");
static_assert(std::is_trivially_copyable_v<Grasp> && std::is_standard_layout_v<Report>,
              "shared structs are plain C structs");

/** A status and, when it is GRASPSPAN_STATUS_OK, a value. */
template <typename T>
struct [[nodiscard]] Result {
  /** What the call returned. */
  Status status;
  /** The answer; value-initialized (all zero / false) unless ok(). */
  T value;

  /** True when the call succeeded and value holds the answer. */
  [[nodiscard]] constexpr bool ok() const noexcept { return status == GRASPSPAN_STATUS_OK; }
  /** Same as ok(). */
  constexpr explicit operator bool() const noexcept { return ok(); }
  /** The value when ok(), otherwise fallback. */
  [[nodiscard]] constexpr T value_or(T fallback) const noexcept { return ok() ? value : fallback; }
};

/** A non-owning view of size() consecutive T (a minimal std::span). */
template <typename T>
class Span {
 public:
  /** The empty view. */
  constexpr Span() noexcept = default;
  /** A view of count elements at data. */
  constexpr Span(T* data, std::size_t count) noexcept : data_(data), size_(count) {}
  /** A view of a C array. */
  template <std::size_t N>
  constexpr Span(T (&array)[N]) noexcept : data_(array), size_(N) {}  // NOLINT: implicit on purpose
  /** Any contiguous container with data() and size() (std::array, std::vector). */
  template <typename C, typename = decltype(std::declval<C&>().data()),
            typename = std::enable_if_t<!std::is_array_v<std::remove_reference_t<C>>>>
  constexpr Span(C& container) noexcept  // NOLINT: implicit on purpose
      : data_(container.data()), size_(container.size()) {}

  /** First element (may be null when empty). */
  [[nodiscard]] constexpr T* data() const noexcept { return data_; }
  /** Number of elements. */
  [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
  /** True when size() == 0. */
  [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
  /** Start of the elements. */
  [[nodiscard]] constexpr T* begin() const noexcept { return data_; }
  /** End of the elements. */
  [[nodiscard]] constexpr T* end() const noexcept { return data_ + size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

/** Section III, early exit: false proves the grasp is not force closure. */
[[nodiscard]] inline Result<bool> filter(const Grasp& grasp) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_filter(&grasp, &r.value);
  return r;
}

/** Section III, all five tests with their certificates. */
[[nodiscard]] inline Result<Report> filter_report(const Grasp& grasp) noexcept {
  Result<Report> r{GRASPSPAN_STATUS_OK, Report{}};
  r.status = graspspan_filter_report(&grasp, &r.value);
  return r;
}

/**
 * Section III on a batch: passes[i] for grasps[i]. The sizes must be equal
 * (GRASPSPAN_STATUS_INVALID_ARGUMENT otherwise, nothing written). Returns
 * the first invalid grasp's status; every grasp is processed.
 */
[[nodiscard]] inline Status filter_batch(Span<const Grasp> grasps, Span<bool> passes) noexcept {
  if (grasps.size() != passes.size()) {
    return GRASPSPAN_STATUS_INVALID_ARGUMENT;
  }
  return graspspan_filter_batch(grasps.data(), grasps.size(), passes.data());
}

/** Section IV: do the friction cones of 1 to 4 contacts positively span R^3? */
[[nodiscard]] inline Result<bool> forces_span(Span<const Contact> contacts) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_forces_span(contacts.data(), contacts.size(), &r.value);
  return r;
}

/** Section V: do the torque sets of 1 to 4 contacts about origin positively span R^3? */
[[nodiscard]] inline Result<bool> torques_span(Span<const Contact> contacts,
                                               const Vec3& origin) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_torques_span(contacts.data(), contacts.size(), origin, &r.value);
  return r;
}

/** The exact complete force-closure test (filter, then GJK on the true cones). */
[[nodiscard]] inline Result<Closure> force_closure(const Grasp& grasp) noexcept {
  Result<Closure> r{GRASPSPAN_STATUS_OK, Closure{}};
  r.status = graspspan_force_closure(&grasp, &r.value);
  return r;
}

/** The paper's linearized baseline: GJK on pyramids of facets (3 to 64) sides. */
[[nodiscard]] inline Result<Closure> force_closure_gjk(const Grasp& grasp,
                                                       std::uint32_t facets = 32) noexcept {
  Result<Closure> r{GRASPSPAN_STATUS_OK, Closure{}};
  r.status = graspspan_force_closure_gjk(&grasp, facets, &r.value);
  return r;
}

/** A static description of any status code; never null. */
[[nodiscard]] inline const char* status_str(std::uint32_t status) noexcept {
  return graspspan_status_str(static_cast<Status>(status));
}

/** The library's version string, "MAJOR.MINOR.PATCH"; never null. */
[[nodiscard]] inline const char* version() noexcept { return graspspan_version(); }

}  // namespace graspspan

#endif /* GRASPSPAN_HPP */
