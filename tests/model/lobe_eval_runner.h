#pragma once
// Runs shaders/tests/lobe_eval.comp (and its compact variant) over a list of records, and builds
// records; shared by cone_shell_test.cpp and lobe_integral_test.cpp.
#include "lobe_test_layout.h"
#include "lobe_test_util.h"
#include "model/cone_shell_ref.h"

#include <vector>

namespace fg::test::lobes {

inline gpu::LobeEvalRecord bounds_record(float th_min, float th_max, uint32_t lobe,
                                         bool importance) {
    gpu::LobeEvalRecord r{};
    r.th_min = th_min;
    r.th_max = th_max;
    r.shell_mode = gpu::kLobeEvalShellBounds;
    r.lobe = lobe;
    r.importance = importance ? 1u : 0u;
    r.xi_mode = gpu::kLobeEvalXiExplicit;
    r.set_size = 1;
    return r;
}

inline gpu::LobeEvalRecord specular_record(glm::vec3 view, float shift, float half_width,
                                           bool importance) {
    gpu::LobeEvalRecord r = bounds_record(0.0f, 0.0f, gpu::kLobeSpecular, importance);
    r.view = view;
    r.shift = shift;
    r.half_width = half_width;
    r.shell_mode = gpu::kLobeEvalShellSpecular;
    return r;
}

inline gpu::LobeEvalRecord hashed(gpu::LobeEvalRecord r, uint32_t seed) {
    r.xi_mode = gpu::kLobeEvalXiHashed;
    r.seed = seed;
    return r;
}

// The double reference of the shell a record builds (from the same float inputs).
inline model::ConeShell reference_shell(const gpu::LobeEvalRecord& r) {
    if (r.shell_mode == gpu::kLobeEvalShellSpecular)
        return model::specular_cone_shell(glm::dvec3(r.view), r.shift, r.half_width);
    return model::make_cone_shell(r.th_min, r.th_max);
}

template <class Out>
std::vector<Out> run_lobe_eval(vk::Context& c, const std::vector<gpu::LobeEvalRecord>& records,
                               uint32_t samples_per_record, bool compact) {
    const gpu::LobeEvalPush push{uint32_t(records.size()), samples_per_record};
    const std::size_t n = records.size() * std::size_t(samples_per_record);
    return run_program<Out, gpu::LobeEvalRecord>(
        c, compact ? "test_lobe_eval_compact" : "test_lobe_eval", gpu::kLobeEvalBindingRecords,
        gpu::kLobeEvalBindingOutput, std::span<const gpu::LobeEvalRecord>(records), n, push, n,
        gpu::kLobeEvalGroupSize);
}

} // namespace fg::test::lobes
