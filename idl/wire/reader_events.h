#pragma once
/// @file
/// DDS reader events as a callback, for a process whose event loop is not
/// Fast DDS's (supervisor, launcher: Boost.Asio). The callback runs on a
/// Fast DDS thread and must only hand over (EventLoop::notify); the loop's
/// turn then takes the samples.
///
/// Lifetime: declare it before the wire::Node whose readers it watches, so
/// that it outlives them (the node deletes its readers, then it goes).

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>

namespace atc::wire {

class ReaderEvents final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit ReaderEvents(std::function<void()> on_event) : on_event_(std::move(on_event)) {}

  /// New samples on `reader` call the callback.
  void watch_data(eprosima::fastdds::dds::DataReader* reader) {
    reader->set_listener(this, eprosima::fastdds::dds::StatusMask::data_available());
  }
  /// Both: a reader of requests whose writer's liveliness says whether
  /// anyone is still there to send them.
  void watch_data_and_liveliness(eprosima::fastdds::dds::DataReader* reader) {
    eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::data_available();
    mask << eprosima::fastdds::dds::StatusMask::liveliness_changed();
    reader->set_listener(this, mask);
  }

  void on_data_available(eprosima::fastdds::dds::DataReader*) override { on_event_(); }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus&) override {
    on_event_();
  }

 private:
  std::function<void()> on_event_;
};

}  // namespace atc::wire
