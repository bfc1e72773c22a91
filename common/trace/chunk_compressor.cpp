#include "trace/chunk_compressor.h"

#include <lz4frame.h>
#include <zstd.h>

namespace servo::trace {

std::string_view compression_name(Compression compression) {
  switch (compression) {
    case Compression::kLz4:
      return "lz4";
    case Compression::kZstd:
      return "zstd";
    case Compression::kNone:
      break;
  }
  return "";
}

struct ChunkCompressor::Codec {
  ZSTD_CCtx* zstd = nullptr;
  LZ4F_cctx* lz4 = nullptr;

  ~Codec() {
    ZSTD_freeCCtx(zstd);
    LZ4F_freeCompressionContext(lz4);
  }
};

ChunkCompressor::ChunkCompressor(Compression compression, int level)
    : compression_(compression), level_(level), codec_(std::make_unique<Codec>()) {
  if (compression_ == Compression::kZstd) {
    codec_->zstd = ZSTD_createCCtx();
  } else if (compression_ == Compression::kLz4) {
    if (LZ4F_isError(LZ4F_createCompressionContext(&codec_->lz4, LZ4F_VERSION))) {
      codec_->lz4 = nullptr;
    }
  }
}

ChunkCompressor::~ChunkCompressor() = default;

bool ChunkCompressor::compress(const std::uint8_t* data, std::size_t size,
                               const std::uint8_t** output, std::size_t* output_size) {
  switch (compression_) {
    case Compression::kNone:
      *output = data;
      *output_size = size;
      return true;

    case Compression::kZstd: {
      if (codec_->zstd == nullptr) return false;
      buffer_.resize(ZSTD_compressBound(size));
      const int level = level_ == 0 ? ZSTD_CLEVEL_DEFAULT : level_;
      const std::size_t written =
          ZSTD_compressCCtx(codec_->zstd, buffer_.data(), buffer_.size(), data, size, level);
      if (ZSTD_isError(written)) return false;
      *output = buffer_.data();
      *output_size = written;
      return true;
    }

    case Compression::kLz4: {
      if (codec_->lz4 == nullptr) return false;
      LZ4F_preferences_t preferences = LZ4F_INIT_PREFERENCES;
      // Declaring the content size lets readers size their output buffer up front.
      preferences.frameInfo.contentSize = size;
      preferences.frameInfo.blockMode = LZ4F_blockIndependent;
      preferences.compressionLevel = level_;
      // Begin/update/end on the kept context: same frame as LZ4F_compressFrame, no per-chunk
      // context allocation.
      buffer_.resize(LZ4F_HEADER_SIZE_MAX + LZ4F_compressBound(size, &preferences));
      std::size_t written =
          LZ4F_compressBegin(codec_->lz4, buffer_.data(), buffer_.size(), &preferences);
      if (LZ4F_isError(written)) return false;
      const std::size_t body = LZ4F_compressUpdate(codec_->lz4, buffer_.data() + written,
                                                   buffer_.size() - written, data, size, nullptr);
      if (LZ4F_isError(body)) return false;
      written += body;
      const std::size_t end = LZ4F_compressEnd(codec_->lz4, buffer_.data() + written,
                                               buffer_.size() - written, nullptr);
      if (LZ4F_isError(end)) return false;
      written += end;
      *output = buffer_.data();
      *output_size = written;
      return true;
    }
  }
  return false;
}

}  // namespace servo::trace
