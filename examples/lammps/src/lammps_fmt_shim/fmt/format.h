// Declarations only, so that Debian's installed LAMMPS headers (29 Sep 2021) parse: they include
// "fmt/format.h", which the liblammps-dev package does not ship (the library has its own fmt 7 compiled in, in the
// inline namespace fmt::v7_lmp; Debian's libfmt-dev is fmt 9 and must NOT be used: a different fmt would be a
// different ABI behind the same names).
//
// Why this is safe:
//   - Every type here is declared but never defined (incomplete). Anything that would need its layout or its value
//     — a class member of an fmt type, a call passing fmt::string_view or fmt::format_args, a by-value return — is a
//     compile error, not a silent mismatch with the library's fmt 7. So if our code compiles, no object of an fmt
//     type crosses between our code and liblammps, and no class layout we use depends on fmt.
//   - make_args_checked is deleted: the LAMMPS header templates that use it (Error::all(file, line, format, args...),
//     utils::logmesg(lmp, format, args...)) fail to compile if our code instantiates them. Our code calls only the
//     plain std::string overloads (Error::all(file, line, std::string), utils::logmesg(lmp, std::string)), which are
//     ordinary exported functions of liblammps with no fmt type in their signature.
//   - A call with a string literal, error->all(FLERR, "text"), picks the template overload and so fails to compile
//     here: write error->all(FLERR, std::string("text")). The compiler enforces this; nothing is left to care.
//   - The inline namespace v7_lmp mirrors the library's, so fmt::string_view names the same entity as in liblammps.
#pragma once

namespace fmt {
inline namespace v7_lmp {
template <typename Char> class basic_string_view;
using string_view = basic_string_view<char>;
template <typename Context> class basic_format_args;
template <typename OutputIt, typename Char> class basic_format_context;
class appender_shim_never_defined;
using format_context = basic_format_context<appender_shim_never_defined, char>;
using format_args = basic_format_args<format_context>;
template <typename... Args, typename S> void make_args_checked(const S&, const Args&...) = delete;
}  // namespace v7_lmp
}  // namespace fmt
