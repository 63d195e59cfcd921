#pragma once
// switch_visit(): std::visit for one variant, compiled to a switch on the alternative's index.
//
// Why not std::visit: libstdc++ 12 dispatches through a table of function pointers, so each
// call is an indirect call the compiler cannot inline, and a result struct returned through
// memory by such a call stalls the caller's wider loads on it. The BSDF and light queries
// run at every path vertex; written as a chain of index tests, which the compiler turns into
// a jump table or a compare, each case is inlined into its caller. Measured in
// bench/trace_bench: docs/BENCHMARKS.md, "Session D".
//
// The valueless-by-exception state cannot occur in Radiant's variants (their alternatives'
// copies do not throw); unlike std::visit, this does not check for it (the last case would
// read a null pointer instead of throwing std::bad_variant_access).

#include <cstddef>
#include <type_traits>
#include <utility>
#include <variant>

namespace radiant {

template <std::size_t I = 0, class F, class Variant>
[[gnu::always_inline]] inline decltype(auto) switch_visit(F&& f, Variant&& v) {
  constexpr std::size_t n = std::variant_size_v<std::remove_cvref_t<Variant>>;
  if constexpr (I + 1 == n) {
    return std::forward<F>(f)(*std::get_if<I>(&v));
  } else {
    if (v.index() == I) return std::forward<F>(f)(*std::get_if<I>(&v));
    return switch_visit<I + 1>(std::forward<F>(f), std::forward<Variant>(v));
  }
}

}  // namespace radiant
