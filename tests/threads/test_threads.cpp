// The thread rules of epcontact.h ("Threads"), exercised by many threads at once; tests/sanitize.sh tsan runs this
// file under ThreadSanitizer (which must stay silent), the ordinary build runs it as a plain test. Each threaded
// run is compared bit for bit with the same work done by one thread: sharing a law, a scene or the library's
// globals must change nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "scenario.hpp"

namespace {

constexpr int threads = 8;
constexpr int64_t steps = 120; // the whole load / unload / chatter / re-load path of scenario::step

struct LawDeleter {
    void operator()(epc_law* law) const { epc_law_destroy(&law); }
};
using LawPtr = std::unique_ptr<epc_law, LawDeleter>;

// FNV-1a over the bit patterns of doubles: two runs hash alike only if every value was bit-identical.
struct Hash {
    uint64_t h = 1469598103934665603ull;
    void add(double x) {
        uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        for (int k = 0; k < 8; ++k) h = (h ^ ((bits >> (8 * k)) & 0xff)) * 1099511628211ull;
    }
};

void run_all(std::vector<std::thread>& pool) {
    for (auto& t : pool) t.join();
    pool.clear();
}

struct LawCase {
    scenario::LawEntry law;
    int32_t effects;
};

std::vector<LawCase> cases() {
    std::vector<LawCase> all;
    for (const auto& law : scenario::catalogue())
        for (int32_t effects : {0, EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING})
            all.push_back(LawCase{law, effects});
    return all;
}

std::string case_name(const testing::TestParamInfo<LawCase>& info) {
    return info.param.law.name + (info.param.effects ? "_all_effects" : "_bare");
}
void PrintTo(const LawCase& c, std::ostream* os) { *os << c.law.name << ", effects " << c.effects; }

struct SharedLaw : testing::TestWithParam<LawCase> {
    void SetUp() override {
        std::string message;
        law.reset(scenario::create(scenario::config(GetParam().law.id, GetParam().effects, false), &message));
        ASSERT_NE(law, nullptr) << message;
        reference = scenario::reference_overlap(law.get());
    }
    LawPtr law;
    double reference = 0;
};

// Runs the path on contacts [begin, end) of `b` in one batch call per step, hashing every output of every step.
void run_slice(const epc_law* law, scenario::Batch& b, double reference, int64_t begin, int64_t end, Hash* hash,
               int32_t* status) {
    for (int64_t k = 0; k < steps; ++k) {
        b.fill(reference, k, begin, end);
        const epc_batch view = b.view(begin, end);
        *status = epc_batch_update(law, &view);
        if (*status != EPC_OK) return;
        for (int64_t i = begin; i < end; ++i) {
            for (int f : {scenario::FORCE, scenario::STIFFNESS, scenario::CONTACT_RADIUS}) hash->add(b.out(i, f));
            for (int d = 0; d < 3; ++d) {
                hash->add(b.out(i, scenario::TANGENTIAL_FORCE, d));
                hash->add(b.out(i, scenario::ROLLING_TORQUE, d));
            }
            hash->add(b.branch[static_cast<size_t>(i)]);
        }
    }
}

void disjoint_slices(const epc_law* law, double reference, bool aos) {
    constexpr int64_t per_thread = 32, count = threads * per_thread;
    scenario::Batch serial(law, count, aos), shared(law, count, aos);
    Hash serial_hash;
    int32_t serial_status = EPC_OK;
    run_slice(law, serial, reference, 0, count, &serial_hash, &serial_status);
    ASSERT_EQ(serial_status, EPC_OK) << epc_last_error();

    std::vector<Hash> hashes(threads);
    std::vector<int32_t> status(threads, EPC_OK);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back(run_slice, law, std::ref(shared), reference, t * per_thread, (t + 1) * per_thread,
                          &hashes[t], &status[t]);
    run_all(pool);
    for (int t = 0; t < threads; ++t) ASSERT_EQ(status[t], EPC_OK) << "thread " << t;
    // The serial hash runs over all contacts per step, the threads' over their own: compare contact by contact
    // through the final state and outputs, and step by step through a per-slice re-run on one thread.
    EXPECT_EQ(shared.state, serial.state);
    EXPECT_EQ(shared.outputs, serial.outputs);
    EXPECT_EQ(shared.branch, serial.branch);
    scenario::Batch again(law, count, aos);
    for (int t = 0; t < threads; ++t) {
        Hash h;
        int32_t s = EPC_OK;
        run_slice(law, again, reference, t * per_thread, (t + 1) * per_thread, &h, &s);
        EXPECT_EQ(h.h, hashes[t].h) << "slice " << t << ": some step differed from the same slice run alone";
    }
}

// Promise: concurrent epc_batch_update calls on one law are fine if their state and output arrays do not overlap
// (here: slices of the very same arrays, the way an OpenMP host splits its contact list).
TEST_P(SharedLaw, ThreadsBatchDisjointSlicesOfOneArraySoA) { disjoint_slices(law.get(), reference, false); }
TEST_P(SharedLaw, ThreadsBatchDisjointSlicesOfOneArrayAoS) { disjoint_slices(law.get(), reference, true); }

// Runs contacts [first, first + n) through the path, one handle each, hashing every output and the final state.
void run_handles(const epc_law* law, double reference, int64_t first, int64_t n, Hash* hash, int32_t* status) {
    int64_t slots = 0;
    epc_law_state_size(law, &slots);
    std::vector<epc_contact*> contacts(static_cast<size_t>(n), nullptr);
    for (auto& c : contacts) {
        *status = epc_contact_create(law, scenario::radius, scenario::mass, &c);
        if (*status != EPC_OK) return;
    }
    for (int64_t k = 0; k < steps && *status == EPC_OK; ++k) {
        for (int64_t i = 0; i < n && *status == EPC_OK; ++i) {
            const epc_contact_input in = scenario::input(scenario::step(reference, first + i, k));
            epc_contact_output out{};
            out.struct_size = sizeof out;
            *status = epc_contact_update_effects(contacts[static_cast<size_t>(i)], &in, &out);
            for (double x : {out.force, out.stiffness, out.contact_radius}) hash->add(x);
            for (int d = 0; d < 3; ++d) {
                hash->add(out.tangential_force[d]);
                hash->add(out.rolling_torque[d]);
            }
            hash->add(out.branch);
        }
    }
    std::vector<double> state(static_cast<size_t>(slots));
    for (auto& c : contacts) {
        if (*status == EPC_OK && slots > 0) *status = epc_contact_get_state(c, state.data(), slots);
        for (double x : state) hash->add(x);
        epc_contact_destroy(&c);
    }
}

// Promise: distinct handles, even of one law, may be used concurrently (created and destroyed too).
TEST_P(SharedLaw, OneHandlePerThread) {
    constexpr int64_t per_thread = 6;
    std::vector<Hash> serial(threads), threaded(threads);
    std::vector<int32_t> serial_status(threads, EPC_OK), status(threads, EPC_OK);
    for (int t = 0; t < threads; ++t)
        run_handles(law.get(), reference, t * per_thread, per_thread, &serial[t], &serial_status[t]);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back(run_handles, law.get(), reference, t * per_thread, per_thread, &threaded[t], &status[t]);
    run_all(pool);
    for (int t = 0; t < threads; ++t) {
        ASSERT_EQ(serial_status[t], EPC_OK) << epc_last_error();
        EXPECT_EQ(status[t], EPC_OK) << "thread " << t;
        EXPECT_EQ(threaded[t].h, serial[t].h) << "thread " << t << " got other numbers than the same work alone";
    }
}

// Promise: the law is immutable; impacts on it from many threads give the single-thread answers.
TEST_P(SharedLaw, ConcurrentImpacts) {
    auto impact = [&](int t, epc_impact_result* r, int32_t* status) {
        r->struct_size = sizeof *r;
        *status = epc_normal_impact(law.get(), scenario::radius, scenario::mass, 0.05 * (t + 1), 0.0, r);
    };
    std::vector<epc_impact_result> serial(threads), threaded(threads);
    std::vector<int32_t> serial_status(threads), status(threads);
    for (int t = 0; t < threads; ++t) impact(t, &serial[t], &serial_status[t]);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(impact, t, &threaded[t], &status[t]);
    run_all(pool);
    for (int t = 0; t < threads; ++t) {
        ASSERT_EQ(serial_status[t], EPC_OK) << epc_last_error();
        EXPECT_EQ(status[t], EPC_OK);
        EXPECT_EQ(std::memcmp(&serial[t], &threaded[t], sizeof serial[t]), 0) << "impact of thread " << t;
    }
}

INSTANTIATE_TEST_SUITE_P(EveryLaw, SharedLaw, testing::ValuesIn(cases()), case_name);

// Promise: epc_last_error() is per thread. Every thread fails with its own value again and again while the others
// fail with theirs and succeed on a shared law in between; each must read its own message back every time, and a
// successful call must not clear it.
TEST(ThreadLocalErrors, EachThreadReadsItsOwnMessageUnderContention) {
    std::string message;
    LawPtr law(scenario::create(scenario::config(EPC_LAW_THORNTON, 0, true), &message));
    ASSERT_NE(law, nullptr) << message;
    constexpr int rounds = 300;
    std::atomic<int> ready{0};
    std::vector<int> wrong(threads, 0), checked(threads, 0);
    std::vector<std::string> first_wrong(threads);
    auto work = [&](int t) {
        ready.fetch_add(1);
        while (ready.load() < threads) std::this_thread::yield(); // start together: maximum contention
        double effective = 0, force = 0;
        epc_contact* contact = nullptr;
        epc_contact_create(law.get(), scenario::radius, 0.0, &contact);
        for (int i = 0; i < rounds; ++i) {
            const int value = -(1000 * (t + 1) + i); // distinct across threads and rounds, printed exactly
            const int32_t status = epc_effective_radius(value, 1.0, &effective);
            epc_contact_update(contact, 1e-7, &force, nullptr, nullptr); // a success in between
            std::this_thread::yield();
            const std::string got = epc_last_error();
            const std::string want = "radius1 = " + std::to_string(value);
            const size_t at = got.find(want);
            const bool exact = at != std::string::npos &&
                               (at + want.size() == got.size() || !std::isdigit(static_cast<unsigned char>(got[at + want.size()])));
            ++checked[t];
            if (status != EPC_ERR_INVALID_ARGUMENT || !exact) {
                if (wrong[t]++ == 0) first_wrong[t] = "status " + std::to_string(status) + ", message \"" + got + "\"";
            }
        }
        epc_contact_destroy(&contact);
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
    run_all(pool);
    for (int t = 0; t < threads; ++t) {
        EXPECT_EQ(checked[t], rounds);
        EXPECT_EQ(wrong[t], 0) << "thread " << t << " read another call's message, first: " << first_wrong[t];
    }
}

// Promise: creating and destroying distinct objects concurrently is safe, and a scene is immutable once loaded:
// threads query one scene's laws while others load and destroy scenes and laws of their own.
TEST(SharedScene, QueriedWhileOtherThreadsCreateAndDestroy) {
    const char* json = R"({"materials": {"steel": {"youngs_modulus": 210e9, "poisson_ratio": 0.3,
        "yield_stress": 1e9}, "wall": {"rigid_flat": true}},
        "interactions": [{"between": ["steel", "steel"], "law": "thornton"},
                         {"between": ["steel", "wall"], "law": "rathbone",
                          "effects": {"tangential": {"friction_coefficient": 0.3}}}]})";
    epc_scene* scene = nullptr;
    ASSERT_EQ(epc_scene_load_string(json, &scene), EPC_OK) << epc_last_error();
    const epc_law* steel_steel = nullptr;
    ASSERT_EQ(epc_scene_law(scene, "steel", "steel", &steel_steel), EPC_OK) << epc_last_error();
    ASSERT_NE(steel_steel, nullptr);
    std::vector<int> failures(threads, 0);
    auto work = [&](int t) {
        for (int i = 0; i < 40; ++i) {
            if (t % 2 == 0) {
                const epc_law* a = nullptr;
                const epc_law* b = nullptr;
                if (epc_scene_law(scene, "steel", "steel", &a) != EPC_OK || a != steel_steel) ++failures[t];
                if (epc_scene_law(scene, "wall", "steel", &b) != EPC_OK || b == nullptr) ++failures[t];
                epc_contact* c = nullptr;
                double f = -1;
                if (epc_contact_create(a, scenario::radius, 0, &c) != EPC_OK ||
                    epc_contact_update(c, 1e-6, &f, nullptr, nullptr) != EPC_OK || !(f > 0))
                    ++failures[t];
                epc_contact_destroy(&c);
            } else {
                epc_scene* own = nullptr;
                if (epc_scene_load_string(json, &own) != EPC_OK) ++failures[t];
                epc_scene_destroy(&own);
                const auto laws = scenario::catalogue();
                const auto& entry = laws[static_cast<size_t>(i) % laws.size()];
                epc_law* law = scenario::create(scenario::config(entry.id, i % scenario::effect_combinations, i % 3 == 0),
                                                nullptr);
                if (!law) ++failures[t];
                epc_law_destroy(&law);
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
    run_all(pool);
    for (int t = 0; t < threads; ++t) EXPECT_EQ(failures[t], 0) << "thread " << t;
    epc_scene_destroy(&scene);
}

}  // namespace
