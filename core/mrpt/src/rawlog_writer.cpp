#include "wallslam/mrpt/rawlog.hpp"

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include "wallslam/error.hpp"
#include "wallslam/mrpt/convert.hpp"

namespace wallslam::mrpt_io {

using core::InputError;
using core::SourceLocation;

namespace fs = std::filesystem;
using namespace mrpt::obs;

struct RawlogWriter::Impl {
  mrpt::io::CFileOutputStream out;
};

RawlogWriter::RawlogWriter(const fs::path& file) : impl_(std::make_unique<Impl>()) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  if (!impl_->out.open(file.string()))
    throw InputError(SourceLocation(file.string()), "cannot create rawlog");
}

RawlogWriter::~RawlogWriter() { close(); }

template <class Ptr>
static void write_object(mrpt::io::CFileOutputStream& out, const Ptr& obs, const std::string& label) {
  obs->sensorLabel = label;
  auto archive = mrpt::serialization::archiveFrom(out);
  archive << *obs;
}

void RawlogWriter::write(const msgs::laser_scan_t& m, const std::string& label) {
  write_object(impl_->out, to_mrpt(m), label);
  ++written_;
}
void RawlogWriter::write(const msgs::odometry_t& m, const std::string& label) {
  write_object(impl_->out, to_mrpt(m), label);
  ++written_;
}
void RawlogWriter::write(const msgs::imu_t& m, const std::string& label) {
  write_object(impl_->out, to_mrpt(m), label);
  ++written_;
}
void RawlogWriter::write(const msgs::sonar_ring_t& m, const std::string& label) {
  write_object(impl_->out, to_mrpt(m), label);
  ++written_;
}
void RawlogWriter::write(const msgs::landmark_observations_t& m, const std::string& label) {
  write_object(impl_->out, to_mrpt(m), label);
  ++written_;
}

void RawlogWriter::close() {
  if (impl_ && impl_->out.fileOpenCorrectly()) impl_->out.close();
}

}  // namespace wallslam::mrpt_io
