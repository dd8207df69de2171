// libFuzzer target: Wavefront OBJ reader (host/scene/obj_reader.h), identity and mirroring
// transforms.
#include "core/error.h"
#include "fuzz_input.h"
#include "scene/obj_reader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const glm::mat4 transform =
        size % 2 ? glm::mat4(1.0f) : glm::scale(glm::mat4(1.0f), glm::vec3(-2.0f, 1.0f, 1.0f));
    try {
        const fg::scene::Mesh m = fg::scene::parse_obj(fg::fuzz::text(data, size), "fuzz.obj", transform);
        if (m.normals.size() != m.positions.size()) std::abort();
        for (const glm::uvec3 t : m.triangles)
            if (t.x >= m.positions.size() || t.y >= m.positions.size() || t.z >= m.positions.size())
                std::abort();
    } catch (const fg::InputError&) {
    }
    return 0;
}
