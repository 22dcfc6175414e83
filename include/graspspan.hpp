/*
 * graspspan.hpp: header-only C++17 wrapper of graspspan.h.
 *
 * No exceptions, no allocation: every call returns a [[nodiscard]]
 * graspspan::Result<T> holding the C status and, when the status is
 * GRASPSPAN_STATUS_OK, the value. The shared structs are the C ones
 * (graspspan::Grasp is graspspan_grasp, ...), so arrays pass straight
 * through. Batches take a graspspan::Span<T>, a pointer-and-size view
 * (std::span itself when compiled as C++20) and return a BatchStatus (the
 * status and the index of the first invalid grasp). filter_batch_into
 * writes any indexable bool sequence (std::vector<bool>, std::bitset,
 * std::vector<std::uint8_t>, C arrays) without allocating.
 *
 * Thread safety: as the C functions, every function is re-entrant and may be
 * called from any number of threads at once on memory no other thread writes.
 * Builds with -fno-exceptions -fno-rtti.
 */
#ifndef GRASPSPAN_HPP
#define GRASPSPAN_HPP

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <type_traits>
#include <utility>

#if __cplusplus >= 202002L && defined(__has_include)
#if __has_include(<span>)
#include <span>
#define GRASPSPAN_HPP_STD_SPAN 1
#endif
#endif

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
/** The complete test's answer with its proof: the wrench certificate of a
 *  "not force closure", the closure witness of a "force closure". */
using Closure = graspspan_closure;

/** The three verdicts of the exact complete test (Closure::verdict). */
enum class Verdict : std::uint32_t {
  /** Proven not force closure (the certificate fields hold the proof). */
  NotForceClosure = GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE,
  /** Proven force closure (the witness fields hold the proof). */
  ForceClosure = GRASPSPAN_VERDICT_FORCE_CLOSURE,
  /** Neither proven (only within the numerical limits of the test). */
  Undecided = GRASPSPAN_VERDICT_UNDECIDED,
};

/** The verdict of a complete test's answer. */
[[nodiscard]] inline Verdict verdict(const Closure& closure) noexcept {
  return static_cast<Verdict>(closure.verdict);
}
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
static_assert(sizeof(Closure) == 260 && alignof(Closure) == 4, "graspspan_closure layout");
static_assert(offsetof(Closure, verdict) == 4 && offsetof(Closure, certificate_force) == 8 &&
                  offsetof(Closure, certificate_torque) == 20 &&
                  offsetof(Closure, certificate_origin) == 32 &&
                  offsetof(Closure, witness_contacts) == 44 &&
                  offsetof(Closure, witness_forces) == 72 &&
                  offsetof(Closure, witness_extra_count) == 156 &&
                  offsetof(Closure, witness_extra_contacts) == 160 &&
                  offsetof(Closure, witness_extra_forces) == 180 &&
                  offsetof(Closure, witness_extra_weights) == 240,
              "graspspan_closure field offsets");
static_assert(sizeof(graspspan_quality_config) == 24 &&
                  offsetof(graspspan_quality_config, max_iterations) == 20,
              "graspspan_quality_config layout");
static_assert(sizeof(graspspan_quality) == 44 && offsetof(graspspan_quality, exit) == 12 &&
                  offsetof(graspspan_quality, direction) == 20,
              "graspspan_quality layout");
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

#if defined(GRASPSPAN_HPP_STD_SPAN)
/** A non-owning view of consecutive T: std::span in C++20. */
template <typename T>
using Span = std::span<T>;
#else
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
#endif

/** Strided coordinates in the caller's arrays (see graspspan_strided_vec3). */
using StridedVec3 = graspspan_strided_vec3;
/** Strided scalars in the caller's arrays (see graspspan_strided_float). */
using StridedFloat = graspspan_strided_float;
/** A batch read in place from the caller's arrays (see graspspan_strided_grasps). */
using StridedGrasps = graspspan_strided_grasps;

/** What a batch call returned and the index of its first invalid grasp. */
struct [[nodiscard]] BatchStatus {
  /** GRASPSPAN_STATUS_OK, an invalid grasp's status, or an argument error. */
  Status status;
  /**
   * The first invalid grasp's index; the batch size when status is OK;
   * meaningless for argument errors (NULL, mismatched sizes), where nothing
   * is written.
   */
  std::size_t first_error_index;

  /** True when every grasp was valid. */
  [[nodiscard]] constexpr bool ok() const noexcept { return status == GRASPSPAN_STATUS_OK; }
  /** Same as ok(). */
  constexpr explicit operator bool() const noexcept { return ok(); }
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

/** Parameters of the grasp quality (the Ferrari-Canny epsilon). */
using QualityConfig = graspspan_quality_config;
/** The grasp quality as a certified interval lower <= epsilon <= upper. */
using Quality = graspspan_quality;

/** The default quality parameters for a grasp (centroid, largest contact distance, 1e-3). */
[[nodiscard]] inline Result<QualityConfig> quality_config_default(const Grasp& grasp) noexcept {
  Result<QualityConfig> r{GRASPSPAN_STATUS_OK, QualityConfig{}};
  r.status = graspspan_quality_config_default(&grasp, &r.value);
  return r;
}

/** The grasp quality epsilon with the given parameters (about 0.6 MB of stack). */
[[nodiscard]] inline Result<Quality> quality(const Grasp& grasp,
                                             const QualityConfig& config) noexcept {
  Result<Quality> r{GRASPSPAN_STATUS_OK, Quality{}};
  r.status = graspspan_grasp_quality(&grasp, &config, &r.value);
  return r;
}

/** The grasp quality epsilon with the default parameters. */
[[nodiscard]] inline Result<Quality> quality(const Grasp& grasp) noexcept {
  const Result<QualityConfig> config = quality_config_default(grasp);
  if (config.status != GRASPSPAN_STATUS_OK) {
    return Result<Quality>{config.status, Quality{}};
  }
  return quality(grasp, config.value);
}

/** The status of a call refused for mismatched sizes (nothing written). */
[[nodiscard]] constexpr BatchStatus size_mismatch() noexcept {
  return BatchStatus{GRASPSPAN_STATUS_INVALID_ARGUMENT, 0};
}

/** Section III on a batch, with the first invalid grasp's index. */
[[nodiscard]] inline BatchStatus filter_batch_indexed(Span<const Grasp> grasps,
                                                      Span<bool> passes) noexcept {
  if (grasps.size() != passes.size()) {
    return size_mismatch();
  }
  BatchStatus r{GRASPSPAN_STATUS_OK, 0};
  r.status = graspspan_filter_batch_indexed(grasps.data(), grasps.size(), passes.data(),
                                            &r.first_error_index);
  return r;
}

/**
 * Section III on a batch into any indexable sequence of bools with a size
 * (std::vector<bool>, std::bitset, std::deque<bool>, std::vector<std::uint8_t>,
 * a C array): passes[i] = answer. Goes through a small buffer on the stack,
 * so it never allocates.
 */
template <typename Bools>
[[nodiscard]] BatchStatus filter_batch_into(Span<const Grasp> grasps, Bools& passes) noexcept {
  constexpr std::size_t chunk = 256;
  if (grasps.size() != static_cast<std::size_t>(std::size(passes))) {
    return size_mismatch();
  }
  BatchStatus first{GRASPSPAN_STATUS_OK, grasps.size()};
  bool buffer[chunk];
  for (std::size_t start = 0; start < grasps.size(); start += chunk) {
    const std::size_t n = grasps.size() - start < chunk ? grasps.size() - start : chunk;
    std::size_t index = 0;
    const Status s = graspspan_filter_batch_indexed(grasps.data() + start, n, buffer, &index);
    if (s != GRASPSPAN_STATUS_OK && first.ok()) {
      first = BatchStatus{s, start + index};
    }
    for (std::size_t i = 0; i < n; ++i) {
      passes[start + i] = buffer[i];
    }
  }
  return first;
}

/** The complete test on a batch: results[i] for grasps[i]. */
[[nodiscard]] inline BatchStatus force_closure_batch(Span<const Grasp> grasps,
                                                     Span<Closure> results) noexcept {
  if (grasps.size() != results.size()) {
    return size_mismatch();
  }
  BatchStatus r{GRASPSPAN_STATUS_OK, 0};
  r.status = graspspan_force_closure_batch(grasps.data(), grasps.size(), results.data(),
                                           &r.first_error_index);
  return r;
}

/** Section III on passes.size() grasps read in place through layout. */
[[nodiscard]] inline BatchStatus filter_batch_strided(const StridedGrasps& layout,
                                                      Span<bool> passes) noexcept {
  BatchStatus r{GRASPSPAN_STATUS_OK, 0};
  r.status = graspspan_filter_batch_strided(&layout, passes.size(), passes.data(),
                                            &r.first_error_index);
  return r;
}

/** The complete test on results.size() grasps read in place through layout. */
[[nodiscard]] inline BatchStatus force_closure_batch_strided(const StridedGrasps& layout,
                                                             Span<Closure> results) noexcept {
  BatchStatus r{GRASPSPAN_STATUS_OK, 0};
  r.status = graspspan_force_closure_batch_strided(&layout, results.size(), results.data(),
                                                   &r.first_error_index);
  return r;
}

/**
 * A strided coordinate array: base, then bytes per grasp, per contact and per
 * component (sizeof(float) for x, y, z side by side).
 */
[[nodiscard]] constexpr StridedVec3 strided_vec3(const float* base, std::size_t grasp_stride,
                                                 std::size_t contact_stride,
                                                 std::size_t component_stride = sizeof(float)) noexcept {
  return StridedVec3{base, grasp_stride, contact_stride, component_stride};
}

/** A strided scalar array: base, then bytes per grasp and per contact. */
[[nodiscard]] constexpr StridedFloat strided_float(const float* base, std::size_t grasp_stride,
                                                   std::size_t contact_stride) noexcept {
  return StridedFloat{base, grasp_stride, contact_stride};
}

#if defined(GRASPSPAN_PARALLEL)
/** filter_batch_indexed on up to threads threads (the calling one included). */
[[nodiscard]] inline BatchStatus filter_batch_parallel(Span<const Grasp> grasps, Span<bool> passes,
                                                       std::size_t threads) noexcept {
  if (grasps.size() != passes.size()) {
    return size_mismatch();
  }
  BatchStatus r{GRASPSPAN_STATUS_OK, 0};
  r.status = graspspan_filter_batch_parallel(grasps.data(), grasps.size(), passes.data(), threads,
                                             &r.first_error_index);
  return r;
}

/** force_closure_batch on up to threads threads (the calling one included). */
[[nodiscard]] inline BatchStatus force_closure_batch_parallel(Span<const Grasp> grasps,
                                                              Span<Closure> results,
                                                              std::size_t threads) noexcept {
  if (grasps.size() != results.size()) {
    return size_mismatch();
  }
  BatchStatus r{GRASPSPAN_STATUS_OK, 0};
  r.status = graspspan_force_closure_batch_parallel(grasps.data(), grasps.size(), results.data(),
                                                    threads, &r.first_error_index);
  return r;
}
#endif

/** Does certificate separate the friction cones of 1 to 4 contacts (Section IV)? */
[[nodiscard]] inline Result<bool> verify_force_certificate(Span<const Contact> contacts,
                                                           const Vec3& certificate) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_verify_force_certificate(contacts.data(), contacts.size(), certificate,
                                                &r.value);
  return r;
}

/** Does certificate separate the torque sets of 1 to 4 contacts about origin (Section V)? */
[[nodiscard]] inline Result<bool> verify_torque_certificate(Span<const Contact> contacts,
                                                            const Vec3& origin,
                                                            const Vec3& certificate) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_verify_torque_certificate(contacts.data(), contacts.size(), origin,
                                                 certificate, &r.value);
  return r;
}

/** Does the wrench (force, torque) about origin prove the grasp is not force closure? */
[[nodiscard]] inline Result<bool> verify_wrench_certificate(const Grasp& grasp, const Vec3& force,
                                                            const Vec3& torque,
                                                            const Vec3& origin) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_verify_wrench_certificate(&grasp, force, torque, origin, &r.value);
  return r;
}

/** verify_wrench_certificate on the certificate of a complete test's answer. */
[[nodiscard]] inline Result<bool> verify_wrench_certificate(const Grasp& grasp,
                                                            const Closure& closure) noexcept {
  return verify_wrench_certificate(grasp, closure.certificate_force, closure.certificate_torque,
                                   closure.certificate_origin);
}

/** Do the seven forces (forces[j] at contact contacts[j]) prove the grasp is
 *  force closure: each inside its friction cone, their wrenches positively
 *  spanning R^6? */
[[nodiscard]] inline Result<bool> verify_closure_witness(const Grasp& grasp,
                                                         const std::uint32_t (&contacts)[7],
                                                         const Vec3 (&forces)[7]) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_verify_closure_witness(&grasp, contacts, forces, &r.value);
  return r;
}

/** Is the answer's verdict proven by its fields: the witness (with its
 *  extras) of a "force closure", the certificate of a "not force closure"?
 *  False for "undecided". */
[[nodiscard]] inline Result<bool> verify_proof(const Grasp& grasp,
                                               const Closure& closure) noexcept {
  Result<bool> r{GRASPSPAN_STATUS_OK, false};
  r.status = graspspan_verify_closure_proof(&grasp, &closure, &r.value);
  return r;
}

/** verify_closure_witness on the witness of a complete test's answer, its
 *  extra forces included. */
[[nodiscard]] inline Result<bool> verify_closure_witness(const Grasp& grasp,
                                                         const Closure& closure) noexcept {
  Closure witness = closure;
  witness.verdict = GRASPSPAN_VERDICT_FORCE_CLOSURE;
  return verify_proof(grasp, witness);
}

/** A static description of any status code; never null. */
[[nodiscard]] inline const char* status_str(std::uint32_t status) noexcept {
  return graspspan_status_str(static_cast<Status>(status));
}

/** The library's version string, "MAJOR.MINOR.PATCH"; never null. */
[[nodiscard]] inline const char* version() noexcept { return graspspan_version(); }

}  // namespace graspspan

#endif /* GRASPSPAN_HPP */
