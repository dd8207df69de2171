#include "image/exr_reader.h"

#include "core/error.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <array>
#include <exception>
#include <fstream>
#include <mutex>
#include <system_error>

namespace fg::image {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
    throw InputError(path.string() + ": " + problem);
}

void check_is_exr(const fs::path& path, uint64_t& file_size) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) fail(path, "no such file");
    if (fs::is_directory(st)) fail(path, "is a directory, not an OpenEXR file");
    file_size = fs::file_size(path, ec);
    if (ec) fail(path, "cannot read: " + ec.message());
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, 4> magic{};
    if (!in.read(reinterpret_cast<char*>(magic.data()), magic.size()))
        fail(path, "not an OpenEXR file (" + std::to_string(file_size) + " bytes, too short)");
    if (magic != std::array<unsigned char, 4>{0x76, 0x2f, 0x31, 0x01})
        fail(path, "not an OpenEXR file (no OpenEXR magic number at byte 0)");
}

void read_attributes(const Imf::Header& header, ExrAttributes& out) {
    for (auto it = header.begin(); it != header.end(); ++it) {
        const Imf::Attribute& a = it.attribute();
        if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&a))
            out.strings[it.name()] = s->value();
        else if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a))
            out.floats[it.name()] = f->value();
        else if (auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a))
            out.floats[it.name()] = static_cast<float>(d->value());
        else if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&a))
            out.ints[it.name()] = i->value();
    }
}

} // namespace

Image read_exr(const fs::path& path, ExrAttributes* attributes) {
    uint64_t file_size = 0;
    check_is_exr(path, file_size);
    // OpenEXR checks a header against these before it sizes any table from it.
    static std::once_flag limits;
    std::call_once(limits, [] {
        Imf::Header::setMaxImageSize(kMaxExrSide, kMaxExrSide);
        Imf::Header::setMaxTileSize(kMaxExrSide, kMaxExrSide);
    });
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        const Imath::Box2i dw = header.dataWindow();
        const int64_t w = int64_t(dw.max.x) - dw.min.x + 1;
        const int64_t h = int64_t(dw.max.y) - dw.min.y + 1;
        const Imf::ChannelList& list = header.channels();
        uint64_t count = 0;
        for (auto c = list.begin(); c != list.end(); ++c) {
            if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
                fail(path, std::string("channel '") + c.name() + "' is subsampled; not supported");
            ++count;
        }
        if (count == 0) fail(path, "has no channels");
        const uint64_t bytes = uint64_t(w) * uint64_t(h) * count * 4;
        if (w > kMaxExrSide || h > kMaxExrSide || bytes > file_size * kMaxExrExpansion + kExrExpansionSlack)
            fail(path, "header declares " + std::to_string(w) + "x" + std::to_string(h) + " pixels of " +
                           std::to_string(count) + " channels, far more than a " +
                           std::to_string(file_size) + "-byte file can hold");

        Image image(static_cast<int>(w), static_cast<int>(h));
        Imf::FrameBuffer frame;
        for (auto c = list.begin(); c != list.end(); ++c) {
            const Imf::PixelType t = c.channel().type;
            if (t == Imf::UINT) {
                Channel& ch = image.add(c.name(), SampleType::Uint);
                frame.insert(c.name(), Imf::Slice::Make(Imf::UINT, ch.ids.data(), dw));
            } else {
                Channel& ch = image.add(c.name(), t == Imf::HALF ? SampleType::Half : SampleType::Float);
                frame.insert(c.name(), Imf::Slice::Make(Imf::FLOAT, ch.values.data(), dw));
            }
        }
        file.setFrameBuffer(frame);
        file.readPixels(dw.min.y, dw.max.y);
        if (attributes) read_attributes(header, *attributes);
        return image;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        fail(path, std::string("cannot read as OpenEXR: ") + e.what());
    }
}

} // namespace fg::image
