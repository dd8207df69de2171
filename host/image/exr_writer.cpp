#include "image/exr_writer.h"

#include "core/error.h"
#include "image/atomic_file.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <exception>
#include <memory>
#include <set>
#include <stdexcept>

namespace fg::image {
namespace {

constexpr float kHalfMax = 65504.0f;

void check_image(const Image& image) {
    if (image.width <= 0 || image.height <= 0)
        throw std::invalid_argument("write_exr: image has no pixels");
    if (image.channels.empty()) throw std::invalid_argument("write_exr: image has no channels");
    std::set<std::string> names;
    for (const Channel& c : image.channels) {
        if (!names.insert(c.name).second || c.name.empty())
            throw std::invalid_argument("write_exr: channel name '" + c.name + "' empty or repeated");
        const std::size_t n = c.type == SampleType::Uint ? c.ids.size() : c.values.size();
        if (n != image.pixel_count())
            throw std::invalid_argument("write_exr: channel '" + c.name + "' has " + std::to_string(n) +
                                        " samples for " + std::to_string(image.pixel_count()) + " pixels");
    }
}

void add_attributes(Imf::Header& header, const ExrAttributes& attributes) {
    auto check_name = [&](const std::string& name) {
        if (name.empty() || header.find(name) != header.end())
            throw std::invalid_argument("write_exr: attribute name '" + name +
                                        "' is empty or reserved by OpenEXR");
    };
    for (const auto& [name, value] : attributes.strings) {
        check_name(name);
        header.insert(name, Imf::StringAttribute(value));
    }
    for (const auto& [name, value] : attributes.floats) {
        check_name(name);
        header.insert(name, Imf::FloatAttribute(value));
    }
    for (const auto& [name, value] : attributes.ints) {
        check_name(name);
        header.insert(name, Imf::IntAttribute(value));
    }
    if (header.find(kVersionAttribute) == header.end())
        header.insert(kVersionAttribute, Imf::StringAttribute(FURGATHER_VERSION));
}

// The samples of one channel as the file will hold them; the image itself is never modified.
struct Plane {
    std::vector<Imath::half> halves;
    std::vector<float> floats; // only when NaN had to be replaced
};

} // namespace

ExrWriteStats write_exr(const std::filesystem::path& path, const Image& image,
                        const ExrAttributes& attributes) {
    check_image(image);
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.lineOrder() = Imf::INCREASING_Y;
    add_attributes(header, attributes);

    ExrWriteStats stats;
    std::vector<std::unique_ptr<Plane>> planes;
    Imf::FrameBuffer frame;
    const std::size_t row_samples = std::size_t(image.width);
    for (const Channel& c : image.channels) {
        const std::size_t clamped_before = stats.clamped, nan_before = stats.nan_replaced;
        auto plane = std::make_unique<Plane>();
        char* base = nullptr;
        Imf::PixelType type = Imf::FLOAT;
        std::size_t stride = 4;
        if (c.type == SampleType::Half) {
            type = Imf::HALF;
            stride = sizeof(Imath::half);
            plane->halves.resize(c.values.size());
            for (std::size_t i = 0; i < c.values.size(); ++i) {
                float v = c.values[i];
                if (std::isnan(v)) {
                    v = 0.0f;
                    ++stats.nan_replaced;
                } else if (std::fabs(v) > kHalfMax) {
                    v = std::copysign(kHalfMax, v);
                    ++stats.clamped;
                }
                plane->halves[i] = Imath::half(v);
            }
            base = reinterpret_cast<char*>(plane->halves.data());
        } else if (c.type == SampleType::Float) {
            base = const_cast<char*>(reinterpret_cast<const char*>(c.values.data()));
            for (std::size_t i = 0; i < c.values.size(); ++i) {
                if (!std::isnan(c.values[i])) continue;
                if (plane->floats.empty()) plane->floats = c.values;
                plane->floats[i] = 0.0f;
                ++stats.nan_replaced;
            }
            if (!plane->floats.empty()) base = reinterpret_cast<char*>(plane->floats.data());
        } else {
            type = Imf::UINT;
            // OpenEXR only reads through the slice pointer when writing.
            base = const_cast<char*>(reinterpret_cast<const char*>(c.ids.data()));
        }
        header.channels().insert(c.name, Imf::Channel(type));
        frame.insert(c.name, Imf::Slice(type, base, stride, stride * row_samples));
        planes.push_back(std::move(plane));
        if (stats.clamped != clamped_before || stats.nan_replaced != nan_before)
            stats.channels.push_back(
                {c.name, stats.clamped - clamped_before, stats.nan_replaced - nan_before});
    }

    AtomicFile out(path);
    try {
        {
            Imf::OutputFile file(out.temp_path().c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(image.height);
        }
        // ~OutputFile writes the line offset table and must swallow its errors (a full disk):
        // reopen to make sure the table is there before the file may replace the target.
        Imf::InputFile check(out.temp_path().c_str());
        if (!check.isComplete()) throw std::runtime_error("the written file is incomplete");
    } catch (const std::exception& e) {
        throw InputError(path.string() + ": cannot write: " + e.what());
    }
    out.commit();
    return stats;
}

} // namespace fg::image

namespace fg::image {

std::vector<std::string> exr_write_warnings(const std::filesystem::path& path,
                                            const ExrWriteStats& stats) {
    std::vector<std::string> lines;
    auto samples = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " sample" : " samples"); };
    for (const ExrWriteStats::ChannelCount& c : stats.channels) {
        const std::string head = "warning: " + path.string() + ": channel " + c.channel + ": ";
        if (c.clamped)
            lines.push_back(head + samples(c.clamped) + " beyond the half-float range (+-65504) " +
                            (c.clamped == 1 ? "was" : "were") + " clamped");
        if (c.nan_replaced)
            lines.push_back(head + samples(c.nan_replaced) + " NaN " +
                            (c.nan_replaced == 1 ? "was" : "were") +
                            " written as 0 (a renderer bug: please report)");
    }
    return lines;
}

} // namespace fg::image
