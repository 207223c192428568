#include "zombie_segments.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <ctime>
#include <string_view>
#include <vector>

namespace activedoor::runtime::fastdds {
namespace {

constexpr std::string_view kPrefix = "fastrtps_";
constexpr std::string_view kLockSuffix = "_el";
constexpr std::size_t kIdDigits = 16;

// "fastrtps_<16 hex>_el" -> "fastrtps_<16 hex>"; empty for any other name.
std::string SegmentOfLockFile(std::string_view name) {
  if (name.size() != kPrefix.size() + kIdDigits + kLockSuffix.size()) return {};
  if (!name.starts_with(kPrefix) || !name.ends_with(kLockSuffix)) return {};
  const std::string_view id = name.substr(kPrefix.size(), kIdDigits);
  for (char c : id) {
    if (!std::isxdigit(static_cast<unsigned char>(c))) return {};
  }
  return std::string(name.substr(0, kPrefix.size() + kIdDigits));
}

}  // namespace

int RemoveZombieSegments(const std::string& directory, std::chrono::seconds min_age) {
  DIR* dir = opendir(directory.c_str());
  if (dir == nullptr) return 0;
  std::vector<std::string> lock_files;
  while (const dirent* entry = readdir(dir)) {
    if (!SegmentOfLockFile(entry->d_name).empty()) lock_files.emplace_back(entry->d_name);
  }
  closedir(dir);

  const std::time_t now = std::time(nullptr);
  int removed = 0;
  for (const std::string& lock_name : lock_files) {
    const std::string lock_path = directory + "/" + lock_name;
    struct stat st {};
    if (lstat(lock_path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (now - st.st_mtime < min_age.count()) continue;
    const int fd = open(lock_path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    // Held by a live owner: not ours to touch. Free: the owner is gone; keep the lock while
    // unlinking, so that nobody else takes the name meanwhile.
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      const std::string segment_path = directory + "/" + SegmentOfLockFile(lock_name);
      if (unlink(segment_path.c_str()) == 0) ++removed;
      unlink(lock_path.c_str());
      flock(fd, LOCK_UN);
    }
    close(fd);
  }
  return removed;
}

}  // namespace activedoor::runtime::fastdds
