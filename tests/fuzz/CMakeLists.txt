# libFuzzer targets, one per parser of outside input (configure with the "fuzz" preset: clang,
# FURGATHER_FUZZ=ON; tools/fuzz builds them, seeds a corpus and runs each for a bounded time).
# The parsers are compiled again here with coverage, ASan and UBSan, without the Vulkan side.
set(src "${PROJECT_SOURCE_DIR}/host")
add_library(furgather_parsers STATIC
    ${src}/scene/byte_reader.h
    ${src}/scene/file_bytes.cpp
    ${src}/scene/groom_builder.cpp
    ${src}/scene/tfx_reader.cpp
    ${src}/scene/hair_reader.cpp
    ${src}/scene/hair_writer.cpp
    ${src}/scene/obj_reader.cpp
    ${src}/scene/stable_math.cpp
    ${src}/scene/procedural_skin.cpp
    ${src}/scene/procedural_groom.cpp
    ${src}/scene/transform.cpp
    ${src}/scene/closest_name.cpp
    ${src}/scene/json_fields.cpp
    ${src}/scene/scene_json.cpp
    ${src}/scene/children_json.cpp
    ${src}/scene/overrides.cpp
    ${src}/scene/settings_schema.cpp
    ${src}/scene/settings_json.cpp
    ${src}/scene/scene_assets.cpp
)
set(FURGATHER_FUZZ_SANITIZERS address,undefined)
target_include_directories(furgather_parsers PUBLIC "${src}" "${PROJECT_SOURCE_DIR}/shaders/shared")
target_link_libraries(furgather_parsers PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_options(furgather_parsers PUBLIC
    -fsanitize=fuzzer-no-link,${FURGATHER_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
target_link_options(furgather_parsers PUBLIC -fsanitize=${FURGATHER_FUZZ_SANITIZERS})

foreach(parser tfx hair obj scene_json)
    add_executable(fuzz_${parser} fuzz_${parser}.cpp)
    target_link_libraries(fuzz_${parser} PRIVATE furgather_parsers)
    target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes small valid seed files (cut from the real assets, and made by the .hair writer).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE furgather_parsers)
