// libFuzzer target: the scene file's parser and checks (the description only: no asset files
// are opened, so the fuzzer explores the JSON, not the disk).
#include "core/error.h"
#include "fuzz_input.h"
#include "scene/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        fg::scene::parse_scene_description(fg::fuzz::text(data, size), "/nonexistent", "fuzz.json");
    } catch (const fg::InputError&) {
    }
    return 0;
}
