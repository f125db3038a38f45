// Access to LAMMPS's own per-neighbour contact history (fix NEIGH_HISTORY, the mechanism pair granular uses) from
// a plugin built against Debian's stock liblammps, whose -dev package installs neither neigh_request.h nor
// fix_neigh_history.h. Both classes are compiled into liblammps (their code runs there: reneighbouring, exchange
// between ranks, restart files); what a pair style needs from them is a handful of public data members:
//   NeighRequest: the flags `size` (cut-off per pair from the radii) and `history` (touching pairs marked at
//                 each build, so that the fix can hand their history to the new list);
//   FixNeighHistory: `firstflag` / `firstvalue` (per neighbour of each local atom: touching, and its history
//                 doubles) and `pair` (the style whose list and transfer_history the fix uses).
// Their order is that of the installed version (LAMMPS 29 Sep 2021, Debian's 20220106 build), checked against the
// machine code of liblammps (pair granular's init_style writes size and history at 0xf8 and 0xfc of its request;
// FixNeighHistory::post_neighbor writes nlocal_neigh at 0x26c, firstflag at 0x278, firstvalue at 0x280 and reads
// pair at 0x288): the NeighRequest fields follow the Pointers base as
//   index, requestor, requestor_instance, id, pair, fix, compute, command, neigh, half, full, occasional, newton,
//   ghost, size, history;
// the FixNeighHistory fields follow the Fix base as nlocal_neigh, nall_neigh, firstflag, firstvalue, pair.
// Every access is checked against values the layout implies (the requestor pointer, the default flags, the
// fix's style name and the list length it was built for), so a LAMMPS with another layout stops with an error
// naming this file instead of writing to the wrong place.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>

#include "fix.h"
#include "neighbor.h"
#include "pair.h"
#include "pointers.h"

namespace epc_lammps {

namespace neigh_layout {
// Mirrors of the two classes' leading data members, in their declaration order; deriving from the installed base
// classes lets the compiler place them exactly as in liblammps (the Itanium C++ ABI puts a derived class's first
// int into the tail padding of Fix, which a fixed offset of sizeof(Fix) would miss). Never instantiated.
struct RequestMirror : LAMMPS_NS::Pointers {
    int index;
    void* requestor;
    int requestor_instance, id, pair, fix, compute, command, neigh, half, full, occasional, newton, ghost, size,
        history;
};
struct HistoryMirror : LAMMPS_NS::Fix {
    int nlocal_neigh, nall_neigh;
    int** firstflag;
    double** firstvalue;
    LAMMPS_NS::Pair* pair;
};
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"  // non-standard-layout classes: offsetof is GCC/Clang-defined
constexpr std::size_t request_requestor = offsetof(RequestMirror, requestor);
constexpr std::size_t request_pair = offsetof(RequestMirror, pair);
constexpr std::size_t request_half = offsetof(RequestMirror, half);
constexpr std::size_t request_full = offsetof(RequestMirror, full);
constexpr std::size_t request_size = offsetof(RequestMirror, size);
constexpr std::size_t request_history = offsetof(RequestMirror, history);
constexpr std::size_t history_nlocal_neigh = offsetof(HistoryMirror, nlocal_neigh);
constexpr std::size_t history_firstflag = offsetof(HistoryMirror, firstflag);
constexpr std::size_t history_firstvalue = offsetof(HistoryMirror, firstvalue);
constexpr std::size_t history_pair = offsetof(HistoryMirror, pair);
#pragma GCC diagnostic pop

template <class T>
T& at(void* object, std::size_t offset) {
    return *reinterpret_cast<T*>(static_cast<char*>(object) + offset);
}
}  // namespace neigh_layout

// Marks the pair style's neighbour request `irequest` as a size list with history. Returns "" on success.
inline std::string request_size_history(LAMMPS_NS::Neighbor* neighbor, int irequest, void* requestor, bool history) {
    using namespace neigh_layout;
    if (irequest < 0 || irequest >= neighbor->nrequest) return "no such neighbour request";
    void* request = neighbor->requests[irequest];
    if (at<void*>(request, request_requestor) != requestor || at<int>(request, request_pair) != 1 ||
        at<int>(request, request_half) != 1 || at<int>(request, request_full) != 0 ||
        (at<int>(request, request_size) | at<int>(request, request_history)) & ~1)
        return "this LAMMPS's NeighRequest is not laid out as src/neigh_history_access.hpp expects";
    at<int>(request, request_size) = 1;
    at<int>(request, request_history) = history ? 1 : 0;
    return "";
}

// The public data of a fix NEIGH_HISTORY.
class NeighHistoryView {
public:
    NeighHistoryView() = default;
    // Checks that `fix` is a NEIGH_HISTORY fix whose pair slot is empty or `pair`; "" on success.
    std::string bind(LAMMPS_NS::Fix* fix, LAMMPS_NS::Pair* pair) {
        using namespace neigh_layout;
        fix_ = nullptr;
        if (!fix || std::strcmp(fix->style, "NEIGH_HISTORY") != 0) return "not a fix NEIGH_HISTORY";
        LAMMPS_NS::Pair*& slot = at<LAMMPS_NS::Pair*>(fix, history_pair);
        if (slot != nullptr && slot != pair)
            return "this LAMMPS's FixNeighHistory is not laid out as src/neigh_history_access.hpp expects";
        slot = pair;
        fix_ = fix;
        return "";
    }
    LAMMPS_NS::Fix* fix() const { return fix_; }
    explicit operator bool() const { return fix_ != nullptr; }
    // The local atom count of the last list build, for the check that the arrays belong to the current list.
    int nlocal_neigh() const { return neigh_layout::at<int>(fix_, neigh_layout::history_nlocal_neigh); }
    int** firstflag() const { return neigh_layout::at<int**>(fix_, neigh_layout::history_firstflag); }
    double** firstvalue() const { return neigh_layout::at<double**>(fix_, neigh_layout::history_firstvalue); }

private:
    LAMMPS_NS::Fix* fix_ = nullptr;
};

}  // namespace epc_lammps
