// "*", "n", "n*", "*m", "n*m" → [lo, hi] within 1..ntypes (the LAMMPS type range syntax of pair_coeff).
#pragma once

#include <cstdlib>
#include <string>

namespace epc_lammps {

inline std::string parse_type_range(const std::string& word, int ntypes, int& lo, int& hi) {
    auto number = [](const std::string& s, int& out) {
        char* end = nullptr;
        const long v = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || *end) return false;
        out = static_cast<int>(v);
        return true;
    };
    const std::size_t star = word.find('*');
    bool ok = true;
    if (star == std::string::npos) {
        ok = number(word, lo);
        hi = lo;
    } else {
        lo = 1;
        hi = ntypes;
        if (star > 0) ok = number(word.substr(0, star), lo);
        if (ok && star + 1 < word.size()) ok = number(word.substr(star + 1), hi);
    }
    if (!ok || lo < 1 || hi > ntypes || lo > hi)
        return "atom type range '" + word + "' not within 1.." + std::to_string(ntypes);
    return "";
}

}  // namespace epc_lammps
