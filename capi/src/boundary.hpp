// The C ABI boundary: every exported function runs its body through `guarded`, which turns every C++ exception
// into a status code and a thread-local message. Nothing C++ escapes.
#pragma once

#include <cstdint>
#include <new>
#include <string>

#include "epcontact/core/error.hpp"

namespace epcontact::capi {

void set_last_error(const std::string& message);

template <class F>
std::int32_t guarded(F&& body) noexcept {
    try {
        body();
        return 0;
    } catch (const Error& e) {
        set_last_error(e.what());
        return static_cast<std::int32_t>(e.status());
    } catch (const std::bad_alloc&) {
        set_last_error("out of memory");
        return static_cast<std::int32_t>(Status::out_of_memory);
    } catch (const std::exception& e) {
        set_last_error(std::string("internal error: ") + e.what());
        return static_cast<std::int32_t>(Status::internal);
    } catch (...) {
        set_last_error("internal error: unknown exception");
        return static_cast<std::int32_t>(Status::internal);
    }
}

inline void require_pointer(const void* pointer, const char* name) {
    if (!pointer) fail(Status::null_pointer, std::string(name) + " is NULL");
}

inline void require_struct_size(std::int64_t given, std::int64_t expected, const char* name) {
    if (given != expected)
        fail(Status::struct_size, std::string(name) + ".struct_size = " + std::to_string(given) + ": this library expects " +
                                      std::to_string(expected) + " (set it to sizeof(" + name + "))");
}

}  // namespace epcontact::capi
