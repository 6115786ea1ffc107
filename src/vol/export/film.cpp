#include "vol/export/film.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <fmt/format.h>

#include <cstring>
#include <optional>
#include <stdexcept>

#include "vol/base/atomic_file.h"
#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol {

namespace {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

}  // namespace

struct FilmWriter::Impl {
    std::filesystem::path path;
    std::optional<AtomicFile> file;
    int width = 0, height = 0;    // the pictures'
    int evenW = 0, evenH = 0;     // the film's
    int frames = 0;
    std::string codec;
    AVFormatContext* format = nullptr;
    AVCodecContext* encoder = nullptr;
    AVStream* stream = nullptr;
    SwsContext* scaler = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    std::vector<std::uint8_t> padded;  // an odd-sided picture with its black row or column

    ~Impl() {
        if (format && format->pb) avio_closep(&format->pb);
        avformat_free_context(format);
        avcodec_free_context(&encoder);
        sws_freeContext(scaler);
        av_frame_free(&frame);
        av_packet_free(&packet);
    }

    [[noreturn]] void fail(std::string_view what, int code) const {
        throw WriteError(fmt::format("{}: {}: {}", shownText(path.string(), 256), what, avError(code)));
    }

    void open(int fps) {
        av_log_set_level(AV_LOG_ERROR);  // the encoders' chatter (x264's settings) stays off stderr
        const AVCodec* c = avcodec_find_encoder_by_name("libx264");
        const bool x264 = c != nullptr;
        if (!c) c = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
        if (!c) throw std::runtime_error(fmt::format("{}: FFmpeg has neither libx264 nor an MPEG-4 encoder", shownText(path.string(), 256)));
        const AVOutputFormat* mp4 = av_guess_format("mp4", nullptr, nullptr);
        if (int e = avformat_alloc_output_context2(&format, mp4, nullptr, file->temporary().c_str()); e < 0) fail("cannot start an MP4 file", e);
        stream = avformat_new_stream(format, nullptr);
        encoder = avcodec_alloc_context3(c);
        frame = av_frame_alloc();
        packet = av_packet_alloc();
        if (!stream || !encoder || !frame || !packet) throw std::bad_alloc();
        encoder->width = evenW;
        encoder->height = evenH;
        encoder->time_base = {1, fps};
        encoder->framerate = {fps, 1};
        encoder->gop_size = 2 * fps;
        encoder->pix_fmt = x264 ? AV_PIX_FMT_YUV444P : AV_PIX_FMT_YUV420P;
        // BT.709, limited range, said in the stream so that players convert back as it was converted
        encoder->colorspace = AVCOL_SPC_BT709;
        encoder->color_primaries = AVCOL_PRI_BT709;
        encoder->color_trc = AVCOL_TRC_IEC61966_2_1;
        encoder->color_range = AVCOL_RANGE_MPEG;
        if (x264) {
            av_opt_set(encoder->priv_data, "crf", "10", 0);
            av_opt_set(encoder->priv_data, "preset", "medium", 0);
            codec = "H.264 (libx264, 4:4:4, crf 10)";
        } else {
            encoder->flags |= AV_CODEC_FLAG_QSCALE;
            encoder->global_quality = FF_QP2LAMBDA * 2;
            codec = "MPEG-4 part 2 (4:2:0, q 2)";
        }
        if (format->oformat->flags & AVFMT_GLOBALHEADER) encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        if (int e = avcodec_open2(encoder, c, nullptr); e < 0) fail(fmt::format("cannot start the {} encoder", c->name), e);
        if (int e = avcodec_parameters_from_context(stream->codecpar, encoder); e < 0) fail("cannot describe the stream", e);
        stream->time_base = encoder->time_base;
        frame->format = encoder->pix_fmt;
        frame->width = evenW;
        frame->height = evenH;
        if (int e = av_frame_get_buffer(frame, 0); e < 0) fail("cannot hold a frame", e);
        scaler = sws_getContext(evenW, evenH, AV_PIX_FMT_RGBA, evenW, evenH, encoder->pix_fmt, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT,
                                nullptr, nullptr, nullptr);
        if (!scaler) throw std::runtime_error(fmt::format("{}: libswscale cannot convert RGBA to {}", shownText(path.string(), 256), codec));
        const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
        if (int e = avio_open(&format->pb, file->temporary().c_str(), AVIO_FLAG_WRITE); e < 0) fail("cannot write", e);
        AVDictionary* options = nullptr;
        av_dict_set(&options, "movflags", "+faststart", 0);  // the index first: players start before the whole file is read
        const int e = avformat_write_header(format, &options);
        av_dict_free(&options);
        if (e < 0) fail("cannot write the MP4 header", e);
    }

    // Sends a frame (nullptr: the end) and writes every packet the encoder gives back.
    void encode(AVFrame* f) {
        if (int e = avcodec_send_frame(encoder, f); e < 0) fail("the encoder refused a frame", e);
        for (;;) {
            const int e = avcodec_receive_packet(encoder, packet);
            if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return;
            if (e < 0) fail("the encoder failed", e);
            if (packet->duration == 0) packet->duration = 1;  // a frame's time: the film's last frame too is shown
            av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
            packet->stream_index = stream->index;
            if (int w = av_interleaved_write_frame(format, packet); w < 0) fail("write failed", w);
        }
    }
};

FilmWriter::FilmWriter(const std::filesystem::path& path, int width, int height, int fps) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.path = path;
    constexpr int kMaxSide = 8192;
    if (width < 2 || height < 2 || width > kMaxSide || height > kMaxSide)
        throw InputError(fmt::format("-o {}: a film of {}x{} pictures; its sides must be 2 to {} pixels", shownText(path.string(), 256), width, height,
                                     kMaxSide));
    if (fps < 1 || fps > 240) throw InputError(fmt::format("-o {}: {} frames a second; expected 1 to 240", shownText(path.string(), 256), fps));
    m.width = width;
    m.height = height;
    m.evenW = width + (width & 1);
    m.evenH = height + (height & 1);
    m.file.emplace(path);
    m.open(fps);
}

FilmWriter::~FilmWriter() = default;

void FilmWriter::add(const RgbaImage& picture) {
    Impl& m = *impl_;
    if (picture.width != m.width || picture.height != m.height)
        throw std::invalid_argument(fmt::format("FilmWriter: a {}x{} frame in a film of {}x{}", picture.width, picture.height, m.width, m.height));
    const std::uint8_t* rgba = picture.pixels.data();
    if (padded()) {  // black, opaque, around the picture's rows
        m.padded.assign(static_cast<std::size_t>(m.evenW) * m.evenH * 4, 0);
        for (std::size_t i = 3; i < m.padded.size(); i += 4) m.padded[i] = 255;
        for (int y = 0; y < m.height; ++y)
            std::memcpy(&m.padded[static_cast<std::size_t>(y) * m.evenW * 4], picture.at(0, y), static_cast<std::size_t>(m.width) * 4);
        rgba = m.padded.data();
    }
    if (int e = av_frame_make_writable(m.frame); e < 0) m.fail("cannot hold a frame", e);
    const int stride = m.evenW * 4;
    sws_scale(m.scaler, &rgba, &stride, 0, m.evenH, m.frame->data, m.frame->linesize);
    m.frame->pts = m.frames++;
    m.encode(m.frame);
}

void FilmWriter::finish() {
    Impl& m = *impl_;
    m.encode(nullptr);
    if (int e = av_write_trailer(m.format); e < 0) m.fail("cannot write the MP4 index", e);
    if (int e = avio_closep(&m.format->pb); e < 0) m.fail("write failed", e);
    m.file->commit();
}

const std::string& FilmWriter::codec() const { return impl_->codec; }
int FilmWriter::frames() const { return impl_->frames; }
int FilmWriter::width() const { return impl_->width; }
int FilmWriter::height() const { return impl_->height; }
bool FilmWriter::padded() const { return impl_->evenW != impl_->width || impl_->evenH != impl_->height; }
const std::filesystem::path& FilmWriter::path() const { return impl_->path; }

}  // namespace vol
