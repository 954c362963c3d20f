#include "gdl/caching_image_reader.hpp"

namespace gdl {

Image CachingImageReader::read(const std::string& path) const {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = cache_.find(path);
        if (it != cache_.end()) return it->second;
    }
    // Decoded outside the lock, so that threads reading other images do not
    // wait; two threads asking for one new path may both decode it.
    Image image = inner_.read(path);
    std::lock_guard<std::mutex> lock(mutex_);
    cache_.emplace(path, image);
    return image;
}

std::size_t CachingImageReader::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return cache_.size();
}

}  // namespace gdl
