// The FFmpeg objects each live in a unique_ptr with their own free function,
// so every exit path (exceptions included) releases them in reverse order.
#include "render/video.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>
#include <system_error>

namespace efsim::render {
namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

struct CodecContextFree {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameFree {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketFree {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsFree {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
// The output context owns its AVIOContext once opened: close that first.
struct FormatFree {
  void operator()(AVFormatContext* f) const {
    if (f->pb) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};

}  // namespace

void VideoOptions::validate() const {
  if (fps_num <= 0 || fps_den <= 0)
    throw std::invalid_argument("video: fps_num and fps_den must be positive");
  if (static_cast<double>(fps_num) / fps_den > 240)
    throw std::invalid_argument("video: more than 240 frames per second");
  if (crf < 0 || crf > 51) throw std::invalid_argument("video: crf must be in 0..51");
  if (mpeg4_bitrate < 100000) throw std::invalid_argument("video: mpeg4_bitrate must be at least 100000");
}

struct VideoWriter::Impl {
  std::filesystem::path path, temp;
  int width = 0, height = 0, frames = 0;
  bool finished = false;
  std::string codec;
  std::unique_ptr<AVFormatContext, FormatFree> format;
  std::unique_ptr<AVCodecContext, CodecContextFree> encoder;
  std::unique_ptr<AVFrame, FrameFree> frame;
  std::unique_ptr<AVPacket, PacketFree> packet;
  std::unique_ptr<SwsContext, SwsFree> sws;
  AVStream* stream = nullptr;  // owned by format

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("video " + path.string() + ": " + what);
  }
  // Sends `f` (nullptr = flush) and writes every packet the encoder returns.
  void encode(const AVFrame* f) {
    if (const int e = avcodec_send_frame(encoder.get(), f); e < 0) fail("encoding failed: " + av_error(e));
    while (true) {
      const int e = avcodec_receive_packet(encoder.get(), packet.get());
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return;
      if (e < 0) fail("encoding failed: " + av_error(e));
      av_packet_rescale_ts(packet.get(), encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int w = av_interleaved_write_frame(format.get(), packet.get()); w < 0)
        fail("cannot write: " + av_error(w));
    }
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, const VideoOptions& o)
    : impl_(std::make_unique<Impl>()) {
  o.validate();
  if (width < 16 || height < 16 || width % 2 || height % 2)
    throw std::invalid_argument("video: width and height must be even and at least 16 (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  Impl& m = *impl_;
  m.path = path;
  m.width = width;
  m.height = height;
  m.temp = path;
  m.temp += ".partial.mp4";
  av_log_set_level(AV_LOG_ERROR);

  AVFormatContext* fc = nullptr;
  if (const int e = avformat_alloc_output_context2(&fc, nullptr, "mp4", m.temp.c_str()); e < 0 || !fc)
    m.fail("cannot set up an MP4 muxer: " + av_error(e));
  m.format.reset(fc);

  const AVCodec* codec = o.prefer_h264 ? avcodec_find_encoder_by_name("libx264") : nullptr;
  if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (!codec) m.fail("neither libx264 nor the MPEG-4 Part 2 encoder is available in this libavcodec");
  m.codec = codec->name;
  m.stream = avformat_new_stream(fc, nullptr);
  if (!m.stream) m.fail("cannot add a video stream");
  m.encoder.reset(avcodec_alloc_context3(codec));
  if (!m.encoder) m.fail("cannot allocate the encoder");
  AVCodecContext* c = m.encoder.get();
  c->width = width;
  c->height = height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{o.fps_den, o.fps_num};
  c->framerate = AVRational{o.fps_num, o.fps_den};
  c->gop_size = 2 * o.fps_num / o.fps_den + 1;  // a key frame about every 2 s: seeking in the report
  c->thread_count = 1;  // one thread: the same bytes on every run, and one core (the benchmark's budget)
  if (fc->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  if (m.codec == "libx264") {
    av_dict_set(&opts, "preset", "veryfast", 0);
    av_dict_set(&opts, "crf", std::to_string(o.crf).c_str(), 0);
  } else {
    c->bit_rate = o.mpeg4_bitrate;
  }
  const int opened = avcodec_open2(c, codec, &opts);
  av_dict_free(&opts);
  if (opened < 0) m.fail("cannot open the " + m.codec + " encoder: " + av_error(opened));
  if (const int e = avcodec_parameters_from_context(m.stream->codecpar, c); e < 0)
    m.fail("cannot set the stream parameters: " + av_error(e));
  m.stream->time_base = c->time_base;
  m.stream->avg_frame_rate = c->framerate;
  if (const int e = avio_open(&fc->pb, m.temp.c_str(), AVIO_FLAG_WRITE); e < 0)
    m.fail("cannot open " + m.temp.string() + " for writing: " + av_error(e));
  AVDictionary* mux = nullptr;
  av_dict_set(&mux, "fflags", "+bitexact", 0);  // no encoder version strings: byte-identical reruns
  const int header = avformat_write_header(fc, &mux);
  av_dict_free(&mux);
  if (header < 0) m.fail("cannot write the MP4 header: " + av_error(header));

  m.frame.reset(av_frame_alloc());
  m.packet.reset(av_packet_alloc());
  if (!m.frame || !m.packet) m.fail("out of memory");
  m.frame->format = c->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  if (const int e = av_frame_get_buffer(m.frame.get(), 0); e < 0) m.fail("cannot allocate a frame: " + av_error(e));
  m.sws.reset(sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                             SWS_BILINEAR, nullptr, nullptr, nullptr));
  if (!m.sws) m.fail("cannot set up the RGBA to YUV conversion");
}

VideoWriter::~VideoWriter() {
  if (!impl_ || impl_->finished) return;
  // Not finished (an exception on the way): close and remove the partial file.
  impl_->format.reset();
  std::error_code ec;
  std::filesystem::remove(impl_->temp, ec);
}

void VideoWriter::add(const Image& img) {
  Impl& m = *impl_;
  if (m.finished) m.fail("add() after finish()");
  if (img.width != m.width || img.height != m.height)
    throw std::invalid_argument("video: frame is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                                ", the video " + std::to_string(m.width) + "x" + std::to_string(m.height));
  if (const int e = av_frame_make_writable(m.frame.get()); e < 0) m.fail("frame not writable: " + av_error(e));
  const std::uint8_t* src[1] = {img.rgba.data()};
  const int stride[1] = {4 * img.width};
  sws_scale(m.sws.get(), src, stride, 0, img.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames++;
  m.encode(m.frame.get());
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  if (m.frames == 0) m.fail("no frames to write");
  m.encode(nullptr);
  if (const int e = av_write_trailer(m.format.get()); e < 0) m.fail("cannot write the MP4 trailer: " + av_error(e));
  if (const int e = avio_closep(&m.format->pb); e < 0) m.fail("cannot close: " + av_error(e));
  std::error_code ec;
  std::filesystem::rename(m.temp, m.path, ec);
  if (ec) m.fail("cannot rename " + m.temp.string() + ": " + ec.message());
  m.finished = true;
}

int VideoWriter::frames() const { return impl_->frames; }
std::string VideoWriter::codec_name() const { return impl_->codec; }

}  // namespace efsim::render
