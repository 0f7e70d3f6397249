#include "engine/world_config.h"

#include "engine/json_reader.h"

namespace fg {

WorldConfig load_world_config(const std::string& file) {
  const nlohmann::json doc = JsonReader::parse_file(file);
  const JsonReader root(doc, file);
  if (root.at("format").string() != "fingergait-world/1")
    root.at("format").fail("expected \"fingergait-world/1\"");
  WorldConfig c;
  c.source_file = file;
  c.dt = root.at("dt").number_in(1e-4, 0.05);
  c.gravity = root.at("gravity").number_in(0, 100);
  const JsonReader contact = root.at("contact");
  c.contact_stiffness = contact.at("stiffness").number_in(10, 1e7);
  c.contact_damping = contact.at("damping").number_in(0.01, 1e5);
  c.surface_layer = contact.at("surface_layer").number_in(0, 0.01);
  c.max_contacts_per_pair = static_cast<int>(contact.at("max_per_pair").integer_in(1, 16));
  c.floor_height = root.at("floor_height").number_in(-10, 10);
  return c;
}

}  // namespace fg
