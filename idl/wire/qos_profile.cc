#include "idl/wire/qos_profile.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

#include "idl/wire/topics.h"
#include "airspace_sim/util/data_dir.h"

namespace atc::wire {

std::string resolve_qos_profile(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv(kQosEnvVar); env != nullptr && *env != '\0') return env;
  return data_path(DataItem::kQosProfiles) + "/clean.xml";
}

void load_qos_profile(const std::string& path) {
  // Fast DDS keeps loaded profiles in a process-wide registry; mirror it so
  // a second load of the same file does not re-register (and complain).
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  const std::string key = std::filesystem::weakly_canonical(path).string();
  if (loaded.contains(key)) return;
  if (!std::filesystem::is_regular_file(path)) throw WireError("QoS profile " + path + ": no such file");
  using eprosima::fastdds::dds::DomainParticipantFactory;
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw WireError("QoS profile " + path + ": Fast DDS could not parse it (see the XMLPARSER errors above)");
  }
  namespace xml = eprosima::fastrtps::xmlparser;
  eprosima::fastrtps::ParticipantAttributes participant;
  if (xml::XMLProfileManager::fillParticipantAttributes("atc_participant", participant, false) != xml::XMLP_ret::XML_OK) {
    throw WireError("QoS profile " + path + ": no participant profile 'atc_participant'");
  }
  for (const char* p : {TopicTraits<msg::AircraftState>::kReaderProfile, TopicTraits<msg::RadarSweep>::kReaderProfile,
                        TopicTraits<msg::SpeedAdvisory>::kReaderProfile, TopicTraits<msg::SimClock>::kReaderProfile,
                        TopicTraits<msg::AircraftLifecycle>::kReaderProfile, TopicTraits<msg::SeparationEvent>::kReaderProfile,
                        TopicTraits<msg::AgentRoster>::kReaderProfile}) {
    eprosima::fastrtps::SubscriberAttributes sub;
    if (xml::XMLProfileManager::fillSubscriberAttributes(p, sub, false) != xml::XMLP_ret::XML_OK) {
      throw WireError("QoS profile " + path + ": no data_reader profile '" + p + "'");
    }
  }
  for (const char* p : {TopicTraits<msg::AircraftState>::kWriterProfile, TopicTraits<msg::RadarSweep>::kWriterProfile,
                        TopicTraits<msg::SpeedAdvisory>::kWriterProfile, TopicTraits<msg::SimClock>::kWriterProfile,
                        TopicTraits<msg::AircraftLifecycle>::kWriterProfile, TopicTraits<msg::SeparationEvent>::kWriterProfile,
                        TopicTraits<msg::AgentRoster>::kWriterProfile}) {
    eprosima::fastrtps::PublisherAttributes pub;
    if (xml::XMLProfileManager::fillPublisherAttributes(p, pub, false) != xml::XMLP_ret::XML_OK) {
      throw WireError("QoS profile " + path + ": no data_writer profile '" + p + "'");
    }
  }
  loaded.insert(key);
}

SurveillanceModel surveillance_from_profile(const std::string& path) {
  // Read this file on its own, with tinyxml2 rather than Fast DDS's parser:
  // Fast DDS's registry keeps the first definition of a profile name (and
  // complains about the second transport of the same id), and every profile
  // file defines "radar_sweep_reader", so a process reading several files
  // (an experiment) must not go through it.
  if (!std::filesystem::is_regular_file(path)) throw WireError("QoS profile " + path + ": no such file");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw WireError("QoS profile " + path + ": not well-formed XML (" + std::string(doc.ErrorStr()) + ")");
  }
  const std::string wanted = TopicTraits<msg::RadarSweep>::kReaderProfile;
  const tinyxml2::XMLElement* dds = doc.FirstChildElement("dds");
  const tinyxml2::XMLElement* profiles = dds ? dds->FirstChildElement("profiles") : doc.FirstChildElement("profiles");
  const tinyxml2::XMLElement* reader = nullptr;
  for (const char* tag : {"data_reader", "subscriber"}) {
    for (auto* e = profiles ? profiles->FirstChildElement(tag) : nullptr; e && !reader; e = e->NextSiblingElement(tag)) {
      if (const char* name = e->Attribute("profile_name"); name && wanted == name) reader = e;
    }
  }
  if (reader == nullptr) throw WireError("QoS profile " + path + ": no data_reader profile '" + wanted + "'");
  std::vector<std::pair<std::string, std::string>> props;
  const auto* policy = reader->FirstChildElement("propertiesPolicy");
  const auto* list = policy ? policy->FirstChildElement("properties") : nullptr;
  for (auto* p = list ? list->FirstChildElement("property") : nullptr; p; p = p->NextSiblingElement("property")) {
    const auto* name = p->FirstChildElement("name");
    const auto* value = p->FirstChildElement("value");
    if (!name || !value || !name->GetText()) throw WireError("QoS profile " + path + ": a property without name or value");
    props.emplace_back(name->GetText(), value->GetText() ? value->GetText() : "");
  }
  try {
    return surveillance_from_properties(props);
  } catch (const std::invalid_argument& e) {
    throw WireError("QoS profile " + path + ": " + e.what());
  }
}

}  // namespace atc::wire
