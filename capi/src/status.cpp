// Versions, status strings and the thread-local error message.
#include <string>

#include "boundary.hpp"
#include "epcontact/epcontact.h"

namespace epcontact::capi {

namespace {
thread_local std::string last_error;
}

void set_last_error(const std::string& message) { last_error = message; }

}  // namespace epcontact::capi

extern "C" {

int32_t epc_version(void) { return EPC_VERSION_NUMBER; }

const char* epc_version_string(void) {
#define EPC_STR2(x) #x
#define EPC_STR(x) EPC_STR2(x)
    return EPC_STR(EPC_VERSION_MAJOR) "." EPC_STR(EPC_VERSION_MINOR) "." EPC_STR(EPC_VERSION_PATCH);
}

int32_t epc_abi_version(void) { return EPC_ABI_VERSION; }

const char* epc_status_string(int32_t status) {
    switch (status) {
        case EPC_OK: return "EPC_OK: success";
        case EPC_ERR_NULL_POINTER: return "EPC_ERR_NULL_POINTER: a required pointer is NULL";
        case EPC_ERR_STRUCT_SIZE: return "EPC_ERR_STRUCT_SIZE: struct_size does not match this library";
        case EPC_ERR_INVALID_ARGUMENT: return "EPC_ERR_INVALID_ARGUMENT: a value is NaN, Inf or out of range";
        case EPC_ERR_UNKNOWN_LAW: return "EPC_ERR_UNKNOWN_LAW: no such law in this library";
        case EPC_ERR_OVERLAP_RANGE: return "EPC_ERR_OVERLAP_RANGE: overlap beyond the law's range";
        case EPC_ERR_INVALID_STATE: return "EPC_ERR_INVALID_STATE: a per-contact state value is impossible";
        case EPC_ERR_ABI_VERSION: return "EPC_ERR_ABI_VERSION: the requested ABI version cannot be served";
        case EPC_ERR_UNSUPPORTED: return "EPC_ERR_UNSUPPORTED: this combination is not supported";
        case EPC_ERR_CAPACITY: return "EPC_ERR_CAPACITY: a buffer is too small";
        case EPC_ERR_OUT_OF_MEMORY: return "EPC_ERR_OUT_OF_MEMORY: allocation failed";
        case EPC_ERR_NO_CONVERGENCE: return "EPC_ERR_NO_CONVERGENCE: an iteration did not finish";
        case EPC_ERR_INTERNAL: return "EPC_ERR_INTERNAL: internal error";
        default: return "EPC_ERR_UNKNOWN_STATUS: not a status code of this library";
    }
}

const char* epc_last_error(void) { return epcontact::capi::last_error.c_str(); }

}  // extern "C"
