/* Export macro of the epcontact C API: with -fvisibility=hidden, only symbols marked EPC_API are exported. */
#ifndef EPCONTACT_EXPORT_H
#define EPCONTACT_EXPORT_H

#if defined(_WIN32)
#  if defined(EPC_BUILDING_SHARED)
#    define EPC_API __declspec(dllexport)
#  elif defined(EPC_STATIC)
#    define EPC_API
#  else
#    define EPC_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define EPC_API __attribute__((visibility("default")))
#else
#  define EPC_API
#endif

#endif /* EPCONTACT_EXPORT_H */
