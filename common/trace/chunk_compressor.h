// Compression of MCAP chunk records. MCAP's "lz4" means the LZ4 *frame* format (magic 04 22 4D 18),
// not the raw block format, and "zstd" a standard zstd frame; "" stores the records as they are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

namespace servo::trace {

enum class Compression { kNone, kLz4, kZstd };

// The string MCAP stores in Chunk.compression and ChunkIndex.compression.
std::string_view compression_name(Compression compression);

// Holds the codec context and output buffer across chunks so steady-state compression does not
// allocate.
class ChunkCompressor {
 public:
  // level 0 picks the codec's default.
  explicit ChunkCompressor(Compression compression, int level = 0);
  ~ChunkCompressor();
  ChunkCompressor(const ChunkCompressor&) = delete;
  ChunkCompressor& operator=(const ChunkCompressor&) = delete;

  Compression compression() const { return compression_; }

  // Returns false (leaving `output` unspecified) if the codec reports an error. With kNone the
  // output is the input itself.
  bool compress(const std::uint8_t* data, std::size_t size, const std::uint8_t** output,
                std::size_t* output_size);

 private:
  struct Codec;
  Compression compression_;
  int level_;
  std::unique_ptr<Codec> codec_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace servo::trace
