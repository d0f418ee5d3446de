#pragma once
// Invariant checks: CHECK and DCHECK, each with the comparing forms _EQ, _NE, _LT, _LE, _GT, _GE.
//
// An invariant is what the code itself guarantees (a count of words matches the words written, an
// index lies inside its array); a failure is a bug in the project, never bad input, which gets a
// diagnostic naming where and what was expected (docs/architecture.md, "Errors"). A failed check
// writes one line to standard error, the source file and line, the check and its expression and,
// for the comparing forms, the value of each side, then aborts:
//
//   tempus/src/box_writer.cpp:251: CHECK_EQ failed: n == m_buffer.size() (5 vs. 7)
//
// CHECK is always compiled in: it guards what is cheap to test and costly to get wrong. DCHECK
// guards index arithmetic in loops that must stay fast: it is checked when NDEBUG is not defined
// (the Debug build type, the asan preset) or when TEMPUS_DCHECK is defined (the CMake option of
// the same name); otherwise its arguments are still compiled, so they stay valid code, but are
// never evaluated and make no code. TEMPUS_DCHECK_IS_ON says which.
//
// The comparing forms compare two integers by their mathematical values, whatever their
// signedness (std::cmp_less and the rest), so CHECK_LT(i, v.size()) with a negative int i fails
// rather than comparing a wrapped-round value. Their operands are integers, enumerations, floating
// point numbers or pointers: the values they print.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <utility>

#if defined(TEMPUS_DCHECK) || !defined(NDEBUG)
#define TEMPUS_DCHECK_IS_ON 1
#else
#define TEMPUS_DCHECK_IS_ON 0
#endif

namespace check::detail {

// Integers that std::cmp_less and the others take: not bool, not the character types.
template <class T>
inline constexpr bool IS_COMPARABLE_INTEGER =
    std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, char> &&
    !std::is_same_v<T, wchar_t> && !std::is_same_v<T, char8_t> && !std::is_same_v<T, char16_t> &&
    !std::is_same_v<T, char32_t>;

template <class T>
inline constexpr bool IS_PRINTABLE = std::is_arithmetic_v<T> || std::is_enum_v<T> ||
                                     std::is_pointer_v<T> || std::is_null_pointer_v<T>;

// One value as text into `out` (room for `size` bytes), as snprintf counts it.
template <class T>
int formatValue(char* out, std::size_t size, const T& v) {
  static_assert(IS_PRINTABLE<T>,
                "a comparing check prints both values: give it integers, "
                "enumerations, floating point numbers or pointers");
  if constexpr (std::is_enum_v<T>) {
    return formatValue(out, size, static_cast<std::underlying_type_t<T>>(v));
  } else if constexpr (std::is_same_v<T, bool>) {
    return std::snprintf(out, size, "%s", v ? "true" : "false");
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    return std::snprintf(out, size, "%lld", static_cast<long long>(v));
  } else if constexpr (std::is_integral_v<T>) {
    return std::snprintf(out, size, "%llu", static_cast<unsigned long long>(v));
  } else if constexpr (std::is_floating_point_v<T>) {
    return std::snprintf(out, size, "%.17g", static_cast<double>(v));
  } else if constexpr (std::is_null_pointer_v<T>) {
    return std::snprintf(out, size, "nullptr");
  } else {
    return std::snprintf(out, size, "%p", const_cast<void*>(static_cast<const volatile void*>(v)));
  }
}

// Writes the failure as one line (one write, so lines of threads failing together do not mix) and
// aborts. `values` is empty for CHECK and DCHECK.
[[noreturn]] [[gnu::cold]] [[gnu::noinline]] inline void fail(const char* file, int line,
                                                              const char* check, const char* expr,
                                                              const char* values) {
  // The file from the top of the source tree: the build maps the tree's absolute path away
  // (check/CMakeLists.txt), and a path a compiler cache made relative to a build folder inside the
  // tree loses its climb out of that folder.
  while (file[0] == '.' && file[1] == '.' && file[2] == '/') file += 3;
  char text[1024];
  const int n = std::snprintf(text, sizeof text, "%s:%d: %s failed: %s%s%s%s\n", file, line, check,
                              expr, values[0] ? " (" : "", values, values[0] ? ")" : "");
  if (n >= int(sizeof text)) text[sizeof text - 2] = '\n';  // cut, but still one line
  std::fputs(text, stderr);
  std::fflush(stderr);
  std::abort();
}

template <class A, class B>
[[noreturn]] [[gnu::cold]] [[gnu::noinline]] void failCompare(const char* file, int line,
                                                              const char* check, const char* expr,
                                                              const A& a, const B& b) {
  char values[256];
  int n = formatValue(values, sizeof values, a);
  if (n >= 0 && std::size_t(n) < sizeof values) {
    const int m = std::snprintf(values + n, sizeof values - std::size_t(n), " vs. ");
    if (m >= 0) n += m;
  }
  if (n >= 0 && std::size_t(n) < sizeof values) {
    formatValue(values + n, sizeof values - std::size_t(n), b);
  }
  fail(file, line, check, expr, values);
}

template <class A, class B>
constexpr bool equal(const A& a, const B& b) {
  if constexpr (IS_COMPARABLE_INTEGER<A> && IS_COMPARABLE_INTEGER<B>) {
    return std::cmp_equal(a, b);
  } else {
    return a == b;
  }
}
template <class A, class B>
constexpr bool less(const A& a, const B& b) {
  if constexpr (IS_COMPARABLE_INTEGER<A> && IS_COMPARABLE_INTEGER<B>) {
    return std::cmp_less(a, b);
  } else {
    return a < b;
  }
}
template <class A, class B>
constexpr bool notEqual(const A& a, const B& b) {
  return !equal(a, b);
}
template <class A, class B>
constexpr bool lessEqual(const A& a, const B& b) {
  return !less(b, a);
}
template <class A, class B>
constexpr bool greater(const A& a, const B& b) {
  return less(b, a);
}
template <class A, class B>
constexpr bool greaterEqual(const A& a, const B& b) {
  return !less(a, b);
}

}  // namespace check::detail

#define TEMPUS_CHECK_IMPL(name, cond)                             \
  do {                                                            \
    if (!(cond)) [[unlikely]] {                                   \
      ::check::detail::fail(__FILE__, __LINE__, name, #cond, ""); \
    }                                                             \
  } while (false)

// Each side is evaluated once.
#define TEMPUS_CHECK_OP_IMPL(name, pred, op, a, b)                                              \
  do {                                                                                          \
    const auto& tempus_check_a_ = (a);                                                          \
    const auto& tempus_check_b_ = (b);                                                          \
    if (!::check::detail::pred(tempus_check_a_, tempus_check_b_)) [[unlikely]] {                \
      ::check::detail::failCompare(__FILE__, __LINE__, name, #a " " op " " #b, tempus_check_a_, \
                                   tempus_check_b_);                                            \
    }                                                                                           \
  } while (false)

#define CHECK(cond) TEMPUS_CHECK_IMPL("CHECK", cond)
#define CHECK_EQ(a, b) TEMPUS_CHECK_OP_IMPL("CHECK_EQ", equal, "==", a, b)
#define CHECK_NE(a, b) TEMPUS_CHECK_OP_IMPL("CHECK_NE", notEqual, "!=", a, b)
#define CHECK_LT(a, b) TEMPUS_CHECK_OP_IMPL("CHECK_LT", less, "<", a, b)
#define CHECK_LE(a, b) TEMPUS_CHECK_OP_IMPL("CHECK_LE", lessEqual, "<=", a, b)
#define CHECK_GT(a, b) TEMPUS_CHECK_OP_IMPL("CHECK_GT", greater, ">", a, b)
#define CHECK_GE(a, b) TEMPUS_CHECK_OP_IMPL("CHECK_GE", greaterEqual, ">=", a, b)

#if TEMPUS_DCHECK_IS_ON
#define DCHECK(cond) TEMPUS_CHECK_IMPL("DCHECK", cond)
#define DCHECK_EQ(a, b) TEMPUS_CHECK_OP_IMPL("DCHECK_EQ", equal, "==", a, b)
#define DCHECK_NE(a, b) TEMPUS_CHECK_OP_IMPL("DCHECK_NE", notEqual, "!=", a, b)
#define DCHECK_LT(a, b) TEMPUS_CHECK_OP_IMPL("DCHECK_LT", less, "<", a, b)
#define DCHECK_LE(a, b) TEMPUS_CHECK_OP_IMPL("DCHECK_LE", lessEqual, "<=", a, b)
#define DCHECK_GT(a, b) TEMPUS_CHECK_OP_IMPL("DCHECK_GT", greater, ">", a, b)
#define DCHECK_GE(a, b) TEMPUS_CHECK_OP_IMPL("DCHECK_GE", greaterEqual, ">=", a, b)
#else
// Compiled, so a DCHECK cannot rot, but an unevaluated operand: no code at all, not even a
// branch never taken, so a release build's loops are the same instructions as without it.
#define DCHECK(cond) static_cast<void>(sizeof(!(cond)))
#define DCHECK_EQ(a, b) static_cast<void>(sizeof(::check::detail::equal(a, b)))
#define DCHECK_NE(a, b) static_cast<void>(sizeof(::check::detail::notEqual(a, b)))
#define DCHECK_LT(a, b) static_cast<void>(sizeof(::check::detail::less(a, b)))
#define DCHECK_LE(a, b) static_cast<void>(sizeof(::check::detail::lessEqual(a, b)))
#define DCHECK_GT(a, b) static_cast<void>(sizeof(::check::detail::greater(a, b)))
#define DCHECK_GE(a, b) static_cast<void>(sizeof(::check::detail::greaterEqual(a, b)))
#endif
