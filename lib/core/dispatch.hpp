#pragma once
// Run-time choices to compile-time ones: dispatch(f, a, b, ...) calls
// f.template operator()<A, B, ...>() for the alternatives A, B, ... equal to the values a, b, ...
// Each value's type lists its alternatives in Alternatives<T> (bool here; enums where they are
// declared). One line per pair loop instead of a ladder of ifs, and a new option is one entry.
#include <array>
#include <cstddef>
#include <utility>

namespace uwx {

template <class T>
struct Alternatives;

template <>
struct Alternatives<bool> {
  static constexpr std::array values{false, true};
};

template <auto... Chosen, class F>
void dispatch(F&& f) {
  f.template operator()<Chosen...>();
}

template <auto... Chosen, class F, class T, class... Rest>
void dispatch(F&& f, T value, Rest... rest) {
  constexpr const auto& alternatives = Alternatives<T>::values;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (void)((value == alternatives[I] ? (dispatch<Chosen..., alternatives[I]>(f, rest...), true)
                                     : false) ||
           ...);
  }
  (std::make_index_sequence<alternatives.size()>{});
}

}  // namespace uwx
