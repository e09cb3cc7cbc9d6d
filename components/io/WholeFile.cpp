#include "io/WholeFile.h"

#include "io/detail/FileOutput.h"

namespace kneesim::io {

void writeWholeFile(const std::string& path, std::string_view bytes) {
  detail::ReplacingFileWriter writer(path);
  writer.write(bytes);
  writer.commit();
}

}  // namespace kneesim::io
