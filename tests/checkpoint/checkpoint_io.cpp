#include "checkpoint_io.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace checkpoint {

namespace {

void put(std::FILE* out, double x) { std::fprintf(out, " %a", x); }
void put_all(std::FILE* out, const double* x, size_t n) {
    for (size_t k = 0; k < n; ++k) put(out, x[k]);
}

// A line split into words, with the reader's position and the line number for messages.
struct Line {
    std::vector<std::string> words;
    size_t at = 0;
    int number = 0;
    bool ok = true;
    std::string error;
    void fail(const std::string& what) {
        if (ok) error = "line " + std::to_string(number) + ": " + what;
        ok = false;
    }
    std::string word() {
        if (at < words.size()) return words[at++];
        fail("too few values");
        return "";
    }
    void expect(const char* keyword) {
        if (word() != keyword) fail(std::string("expected '") + keyword + "'");
    }
    double real() {
        const std::string w = word();
        char* end = nullptr;
        const double x = std::strtod(w.c_str(), &end);
        if (w.empty() || *end) fail("not a number: '" + w + "'");
        return x;
    }
    int64_t integer() {
        const std::string w = word();
        char* end = nullptr;
        const long long x = std::strtoll(w.c_str(), &end, 10);
        if (w.empty() || *end) fail("not an integer: '" + w + "'");
        return x;
    }
    void reals(double* x, size_t n) {
        for (size_t k = 0; k < n; ++k) x[k] = real();
    }
    void end() {
        if (at != words.size()) fail("trailing values");
    }
};

}  // namespace

void write(std::FILE* out, const std::string& written_by, const std::vector<Record>& records) {
    std::fprintf(out, "%s\nwritten_by %s\nrecords %zu\n", magic, written_by.c_str(), records.size());
    for (const Record& r : records) {
        const epc_law_config& c = r.config;
        std::fprintf(out, "record %s law %d second_body %d effects %d rolling_model %d limit_damping %d\n",
                     r.law_name.c_str(), c.law, c.second_body, c.effects, c.rolling_model, c.limit_damping);
        std::fprintf(out, "materials");
        for (const epc_material& m : {c.material1, c.material2}) {
            put(out, m.youngs_modulus);
            put(out, m.poisson_ratio);
            put(out, m.yield_stress);
        }
        std::fprintf(out, "\nyield_pressure_factor");
        put(out, c.yield_pressure_factor);
        std::fprintf(out, "\neffect_parameters");
        put(out, c.restitution);
        put(out, c.friction_coefficient);
        put(out, c.rolling_friction);
        std::fprintf(out, "\nparameters %d", c.parameter_count);
        put_all(out, c.parameters, static_cast<size_t>(c.parameter_count));
        std::fprintf(out, "\ncontact");
        put(out, r.effective_radius);
        put(out, r.effective_mass);
        std::fprintf(out, "\nhistory_steps %lld\nslots %zu", static_cast<long long>(r.history_steps),
                     r.slot_names.size());
        for (const std::string& s : r.slot_names) std::fprintf(out, " %s", s.c_str());
        std::fprintf(out, "\nstate");
        put_all(out, r.state.data(), r.state.size());
        std::fprintf(out, "\ncontinuation %zu\n", r.continuation.size());
        for (const Step& s : r.continuation) {
            const epc_contact_input& i = s.input;
            const epc_contact_output& o = s.output;
            std::fprintf(out, "in");
            put(out, i.overlap);
            put(out, i.overlap_rate);
            put_all(out, i.normal, 3);
            put_all(out, i.tangential_increment, 3);
            put_all(out, i.rotation_increment, 3);
            std::fprintf(out, " out");
            put(out, o.force);
            put(out, o.stiffness);
            put(out, o.contact_radius);
            std::fprintf(out, " %d", o.branch);
            put_all(out, o.tangential_force, 3);
            put_all(out, o.rolling_torque, 3);
            std::fprintf(out, "\n");
        }
        std::fprintf(out, "final_state");
        put_all(out, r.final_state.data(), r.final_state.size());
        std::fprintf(out, "\n");
    }
    std::fprintf(out, "end\n");
}

bool read(const std::string& path, std::string* written_by, std::vector<Record>* records, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = "cannot open " + path;
        return false;
    }
    int number = 0;
    auto next = [&]() {
        Line l;
        std::string text;
        if (std::getline(in, text)) {
            ++number;
            std::istringstream words(text);
            for (std::string w; words >> w;) l.words.push_back(w);
        }
        l.number = number;
        return l;
    };
    std::string first;
    std::getline(in, first);
    ++number;
    if (first != magic) {
        *error = "not a checkpoint (first line '" + first + "')";
        return false;
    }
    Line l = next();
    l.expect("written_by");
    *written_by = l.word();
    l.end();
    Line count_line = next();
    count_line.expect("records");
    const int64_t count = count_line.integer();
    count_line.end();
    std::vector<Line> lines; // every line read, for their errors
    lines.push_back(l);
    lines.push_back(count_line);
    for (int64_t n = 0; n < count && lines.back().ok; ++n) {
        Record r;
        epc_law_config& c = r.config;
        epc_law_config_init(&c);
        Line h = next();
        h.expect("record");
        r.law_name = h.word();
        h.expect("law");
        c.law = static_cast<int32_t>(h.integer());
        h.expect("second_body");
        c.second_body = static_cast<int32_t>(h.integer());
        h.expect("effects");
        c.effects = static_cast<int32_t>(h.integer());
        h.expect("rolling_model");
        c.rolling_model = static_cast<int32_t>(h.integer());
        h.expect("limit_damping");
        c.limit_damping = static_cast<int32_t>(h.integer());
        h.end();
        Line m = next();
        m.expect("materials");
        for (epc_material* mat : {&c.material1, &c.material2}) {
            mat->youngs_modulus = m.real();
            mat->poisson_ratio = m.real();
            mat->yield_stress = m.real();
        }
        m.end();
        Line y = next();
        y.expect("yield_pressure_factor");
        c.yield_pressure_factor = y.real();
        y.end();
        Line e = next();
        e.expect("effect_parameters");
        c.restitution = e.real();
        c.friction_coefficient = e.real();
        c.rolling_friction = e.real();
        e.end();
        Line p = next();
        p.expect("parameters");
        c.parameter_count = static_cast<int32_t>(p.integer());
        if (c.parameter_count < 0 || c.parameter_count > EPC_MAX_LAW_PARAMETERS) p.fail("bad parameter count");
        else p.reals(c.parameters, static_cast<size_t>(c.parameter_count));
        p.end();
        Line k = next();
        k.expect("contact");
        r.effective_radius = k.real();
        r.effective_mass = k.real();
        k.end();
        Line hs = next();
        hs.expect("history_steps");
        r.history_steps = hs.integer();
        hs.end();
        Line sl = next();
        sl.expect("slots");
        const int64_t slots = sl.integer();
        for (int64_t s = 0; s < slots && sl.ok; ++s) r.slot_names.push_back(sl.word());
        sl.end();
        Line st = next();
        st.expect("state");
        r.state.resize(static_cast<size_t>(slots > 0 ? slots : 0));
        st.reals(r.state.data(), r.state.size());
        st.end();
        Line cn = next();
        cn.expect("continuation");
        const int64_t steps = cn.integer();
        cn.end();
        for (Line* x : {&h, &m, &y, &e, &p, &k, &hs, &sl, &st, &cn}) lines.push_back(*x);
        for (int64_t s = 0; s < steps && lines.back().ok; ++s) {
            Step step{};
            step.input.struct_size = sizeof step.input;
            step.output.struct_size = sizeof step.output;
            Line u = next();
            u.expect("in");
            step.input.overlap = u.real();
            step.input.overlap_rate = u.real();
            u.reals(step.input.normal, 3);
            u.reals(step.input.tangential_increment, 3);
            u.reals(step.input.rotation_increment, 3);
            u.expect("out");
            step.output.force = u.real();
            step.output.stiffness = u.real();
            step.output.contact_radius = u.real();
            step.output.branch = static_cast<int32_t>(u.integer());
            u.reals(step.output.tangential_force, 3);
            u.reals(step.output.rolling_torque, 3);
            u.end();
            lines.push_back(u);
            r.continuation.push_back(step);
        }
        Line f = next();
        f.expect("final_state");
        r.final_state.resize(r.state.size());
        f.reals(r.final_state.data(), r.final_state.size());
        f.end();
        lines.push_back(f);
        records->push_back(r);
    }
    Line last = next();
    last.expect("end");
    lines.push_back(last);
    for (const Line& x : lines)
        if (!x.ok) {
            *error = x.error;
            return false;
        }
    return true;
}

}  // namespace checkpoint
