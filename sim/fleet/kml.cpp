#include "sim/fleet/kml.h"

#include <fmt/format.h>

#include "sim/fleet/fleet.h"
#include "support/xml_text.h"

namespace csl::sim {
namespace {

// KML colours are aabbggrr.
struct StatusStyle {
  ir::TaskStatus status;
  const char* colour;
};
constexpr StatusStyle kStyles[] = {{ir::TaskStatus::Todo, "ff00ffff"},
                                   {ir::TaskStatus::Assigned, "ffff8000"},
                                   {ir::TaskStatus::Done, "ff00c000"},
                                   {ir::TaskStatus::Cancelled, "ff909090"}};

void append_coordinates(std::string& out, const std::vector<GeoPosition>& points, bool close) {
  out += "<coordinates>";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += fmt::format("{}{:.9f},{:.9f},{:.2f}", i == 0 ? "" : " ", points[i].lon, points[i].lat, points[i].alt);
  }
  if (close && !points.empty()) {
    out += fmt::format(" {:.9f},{:.9f},{:.2f}", points[0].lon, points[0].lat, points[0].alt);
  }
  out += "</coordinates>";
}

void append_task_geometry(std::string& out, const KmlTask& task) {
  switch (task.kind) {
    case ir::PrimitiveKind::VisitPoint:
    case ir::PrimitiveKind::LoiterPoint:
      out += "<Point>";
      append_coordinates(out, {task.points.begin(), task.points.begin() + 1}, false);
      out += "</Point>";
      return;
    case ir::PrimitiveKind::VisitLine:
    case ir::PrimitiveKind::PatrolLine:
      out += "<LineString><tessellate>1</tessellate>";
      append_coordinates(out, task.points, false);
      out += "</LineString>";
      return;
    case ir::PrimitiveKind::SweepArea:
    case ir::PrimitiveKind::PatrolArea:
      out += "<Polygon><outerBoundaryIs><LinearRing>";
      append_coordinates(out, task.points, true);
      out += "</LinearRing></outerBoundaryIs></Polygon>";
      return;
  }
}

}  // namespace

std::string write_kml(const std::vector<KmlTrack>& tracks, const std::vector<KmlTask>& tasks,
                      std::string_view document_name, const std::vector<KmlVehicle>& vehicles) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  out += fmt::format("<name>{}</name>\n", escape_xml_text(document_name));
  for (const StatusStyle& s : kStyles) {
    out += fmt::format(
        "<Style id=\"task-{0}\"><IconStyle><color>{1}</color></IconStyle>"
        "<LineStyle><color>{1}</color><width>3</width></LineStyle>"
        "<PolyStyle><color>{2}</color></PolyStyle></Style>\n",
        ir::to_string(s.status), s.colour, std::string("60") + (s.colour + 2));
  }
  out += "<Style id=\"track\"><LineStyle><color>ff0000ff</color><width>2</width></LineStyle></Style>\n";
  if (!vehicles.empty()) out += "<Folder><name>Vehicles</name>\n";
  for (const KmlVehicle& v : vehicles) {
    out += fmt::format("<Placemark><name>{}</name>", escape_xml_text(v.id));
    if (!v.description.empty()) {
      out += fmt::format("<description>{}</description>", escape_xml_text(v.description));
    }
    out += "<Style><IconStyle>";
    if (v.heading) out += fmt::format("<heading>{:.1f}</heading>", *v.heading);
    out += "<Icon><href>http://maps.google.com/mapfiles/kml/shapes/airports.png</href></Icon>"
           "</IconStyle></Style><Point><altitudeMode>absolute</altitudeMode>";
    append_coordinates(out, {v.position}, false);
    out += "</Point></Placemark>\n";
  }
  if (!vehicles.empty()) out += "</Folder>\n";
  out += "<Folder><name>Tracks</name>\n";
  for (const KmlTrack& track : tracks) {
    out += fmt::format("<Placemark><name>{}</name><styleUrl>#track</styleUrl>", escape_xml_text(track.vehicle_id));
    out += "<LineString><altitudeMode>absolute</altitudeMode>";
    append_coordinates(out, track.points, false);
    out += "</LineString></Placemark>\n";
  }
  out += "</Folder>\n<Folder><name>Tasks</name>\n";
  for (const KmlTask& task : tasks) {
    if (task.points.empty()) continue;
    out += fmt::format("<Placemark><name>{}</name>", escape_xml_text(task.id));
    out += fmt::format("<description>mission {}, {}, {}{}</description>", escape_xml_text(task.mission),
                       ir::to_string(task.kind), ir::to_string(task.status),
                       task.agent_id.empty() ? "" : ", agent " + escape_xml_text(task.agent_id));
    out += fmt::format("<styleUrl>#task-{}</styleUrl>", ir::to_string(task.status));
    append_task_geometry(out, task);
    out += "</Placemark>\n";
  }
  out += "</Folder>\n</Document>\n</kml>\n";
  return out;
}

std::vector<KmlTrack> kml_tracks(const Fleet& fleet) {
  std::vector<KmlTrack> tracks;
  const double alt0 = fleet.frame().origin().alt;
  for (const Vehicle& v : fleet.vehicles()) {
    KmlTrack track{v.id(), {}};
    const double alt = alt0 + v.params().altitude;
    for (const TrackPoint& p : v.track()) track.points.push_back(fleet.frame().to_geo(p.position, alt));
    track.points.push_back(fleet.frame().to_geo(v.pose().position, alt));
    tracks.push_back(std::move(track));
  }
  return tracks;
}

std::vector<KmlTask> kml_tasks(const ir::TaskState& state) {
  std::vector<KmlTask> tasks;
  for (const ir::TaskRecord& record : state.tasks) {
    if (!record.definition) continue;
    KmlTask task;
    task.id = record.id;
    task.mission = record.mission;
    task.status = record.status;
    task.agent_id = record.agent_id;
    task.kind = record.definition->kind();
    for (const ast::Point& p : record.definition->points) {
      task.points.push_back({p.lat, p.lon, p.alt.value_or(0)});
    }
    tasks.push_back(std::move(task));
  }
  return tasks;
}

}  // namespace csl::sim
