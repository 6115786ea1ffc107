#include "remote_protocol.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "vol/base/error.h"
#include "vol/base/input_file.h"
#include "vol/base/json_document.h"
#include "vol/base/text.h"
#include "vol/base/validate.h"

namespace vol::viewer {

namespace {

using nlohmann::json;

const char* projectionName(Projection p) { return p == Projection::Perspective ? "perspective" : "orthographic"; }

json cameraJson(const SharedState& s) {
    return {{"azimuth", s.azimuth}, {"elevation", s.elevation}, {"zoom", s.zoom},
            {"target", {s.target.x, s.target.y, s.target.z}}, {"projection", projectionName(s.projection)}};
}

float number(const json& v, const char* field, const NumberRule& rule) {
    if (!v.is_number()) throw InputError(fmt::format("{}: expected a number, got {}", field, shownText(v.dump(), 60)));
    return static_cast<float>(requireInRange(field, v.get<double>(), rule));
}

const json& stringField(const json& doc, const char* field) {
    if (!doc.contains(field) || !doc[field].is_string()) throw InputError(fmt::format("{}: expected a text field \"{}\"", doc.value("command", ""), field));
    return doc[field];
}

void allowFields(const json& doc, std::initializer_list<const char*> fields) {
    for (const auto& [key, value] : doc.items()) {
        if (key == "command" || key == "seq") continue;
        bool known = false;
        for (const char* f : fields) known = known || key == f;
        if (!known) {
            std::string list;
            for (const char* f : fields) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", f);
            throw InputError(fmt::format("{}: unknown field {}; expected {}", doc["command"].get<std::string>(), quotedText(key, 60),
                                         list.empty() ? "none" : list));
        }
    }
}

Feature featureOf(const json& doc) {
    const std::string name = stringField(doc, "feature").get<std::string>();
    const auto f = parseFeature(name);
    if (!f) throw InputError(fmt::format("{}: unknown feature {}", doc["command"].get<std::string>(), quotedText(name, 60)));
    return *f;
}

void parseCamera(const json& doc, ViewCommand& c) {
    using namespace vol::rules;
    allowFields(doc, {"azimuth", "elevation", "zoom", "target", "projection"});
    if (doc.contains("azimuth")) c.azimuth = number(doc["azimuth"], "camera: azimuth", kAzimuth);
    if (doc.contains("elevation")) c.elevation = number(doc["elevation"], "camera: elevation", kElevation);
    if (doc.contains("zoom")) c.zoom = number(doc["zoom"], "camera: zoom", kZoom);
    if (doc.contains("target")) {
        const json& t = doc["target"];
        if (!t.is_array() || t.size() != 3) throw InputError("camera: target: expected [X, Y, Z]");
        c.target = glm::vec3(number(t[0], "camera: target", kTarget), number(t[1], "camera: target", kTarget), number(t[2], "camera: target", kTarget));
    }
    if (doc.contains("projection")) {
        const std::string p = stringField(doc, "projection").get<std::string>();
        if (p != "orthographic" && p != "perspective")
            throw InputError(fmt::format("camera: projection: expected orthographic or perspective, got {}", quotedText(p, 60)));
        c.projection = p == "perspective" ? Projection::Perspective : Projection::Orthographic;
    }
}

// The state's fields, as stateToJson writes them. @throws json::exception for a missing or mistyped field.
SharedState stateFromJson(const json& s) {
    SharedState st;
    st.mapping = s.at("mapping").dump();
    const json& cam = s.at("camera");
    st.azimuth = cam.at("azimuth").get<float>(), st.elevation = cam.at("elevation").get<float>(), st.zoom = cam.at("zoom").get<float>();
    const json& t = cam.at("target");
    st.target = glm::vec3(t.at(0).get<float>(), t.at(1).get<float>(), t.at(2).get<float>());
    st.projection = cam.at("projection").get<std::string>() == "perspective" ? Projection::Perspective : Projection::Orthographic;
    st.selection = s.at("selection").get<std::string>();
    return st;
}

}  // namespace

SharedState parseState(std::string_view text, const std::string& where) {
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) throw InputError(fmt::format("{}: expected a JSON object {{\"mapping\": ..., \"camera\": ..., \"selection\": ...}}", where));
    try {
        return stateFromJson(doc);
    } catch (const json::exception& x) {
        throw InputError(fmt::format("{}: not a viewer state ({})", where, shownText(x.what(), 200)));
    }
}

std::string stateToJson(const SharedState& s) {
    json mapping = json::parse(s.mapping, nullptr, false);
    if (mapping.is_discarded()) mapping = nullptr;
    return json{{"mapping", mapping}, {"camera", cameraJson(s)}, {"selection", s.selection}}.dump();
}

ViewCommand parseCommandLine(std::string_view line, const Table& table) {
    if (findNestingBeyond(line, kMaxCommandDepth) != std::string_view::npos)
        throw InputError(fmt::format("JSON nested deeper than {} levels", kMaxCommandDepth));
    const json doc = json::parse(line, nullptr, false);
    if (doc.is_discarded()) throw InputError(fmt::format("not valid JSON: {}", quotedText(line, 60)));
    if (!doc.is_object()) throw InputError("expected a JSON object, such as {\"command\": \"state\"}");
    ViewCommand c;
    if (doc.contains("seq")) {
        const json& s = doc["seq"];
        if (!s.is_number_unsigned()) throw InputError("seq: expected a whole number");
        c.seq = s.get<std::uint64_t>();
    }
    if (doc.contains("token")) {
        if (doc.size() != 1 || !doc["token"].is_string()) throw InputError("a token line is {\"token\": \"...\"} and nothing else");
        c.kind = ViewCommand::Kind::Token, c.name = "token", c.token = doc["token"].get<std::string>();
        return c;
    }
    if (!doc.contains("command") || !doc["command"].is_string())
        throw InputError("expected a \"command\": map, unmap, mapping, camera, select or state");
    c.name = doc["command"].get<std::string>();
    if (c.name == "map") {
        allowFields(doc, {"feature", "dimension", "value"});
        c.kind = ViewCommand::Kind::Map;
        c.feature = featureOf(doc);
        if (doc.contains("dimension") == doc.contains("value")) throw InputError("map: expected either \"dimension\" or \"value\"");
        if (doc.contains("dimension")) {
            const std::string name = stringField(doc, "dimension").get<std::string>();
            c.column = table.find(name);
            if (!c.column) throw InputError(fmt::format("map: unknown dimension {}", quotedText(name, 60)));
        } else {
            c.value = number(doc["value"], "map: value", rules::kUnit);
        }
    } else if (c.name == "unmap") {
        allowFields(doc, {"feature"});
        c.kind = ViewCommand::Kind::Unmap;
        c.feature = featureOf(doc);
    } else if (c.name == "mapping") {
        allowFields(doc, {"mapping"});
        if (!doc.contains("mapping")) throw InputError("mapping: expected a field \"mapping\" (a mapping file's JSON)");
        c.kind = ViewCommand::Kind::Mapping;
        c.mapping = parseMappingJson(doc["mapping"].dump(), "mapping", table);
    } else if (c.name == "camera") {
        c.kind = ViewCommand::Kind::Camera;
        parseCamera(doc, c);
    } else if (c.name == "select") {
        allowFields(doc, {"expression"});
        c.kind = ViewCommand::Kind::Select;
        c.expression = stringField(doc, "expression").get<std::string>();
    } else if (c.name == "state") {
        allowFields(doc, {});
        c.kind = ViewCommand::Kind::State;
    } else {
        throw InputError(fmt::format("unknown command {}; expected map, unmap, mapping, camera, select or state", quotedText(c.name, 60)));
    }
    return c;
}

// ---- the listener ----

RemoteListener::RemoteListener(const std::string& address, int port, std::string token, const LineLimits& limits, Log log)
    : server_(address, port, limits), token_(std::move(token)), log_(std::move(log)) {
    if (!log_) log_ = [](const std::string& s) { std::fprintf(stderr, "volumetrics view: %s\n", s.c_str()); };
    if (!server_.loopback() && token_.empty())
        throw InputError(fmt::format("--listen-address {}: off the loopback address a token is required (--token-file FILE or "
                                     "the environment variable VOLUMETRICS_TOKEN)",
                                     server_.address()));
}

std::string RemoteListener::status() const {
    return fmt::format("listening on {}:{}{}", server_.address(), server_.port(),
                       server_.connected() ? fmt::format(" ({})", server_.clientName()) : std::string());
}

void RemoteListener::refuse(const std::string& why, std::optional<std::uint64_t> seq) {
    ++refused_;
    log_(fmt::format("remote {}: refused: {}", server_.clientName(), why));
    json a{{"error", why}};
    if (seq) a["seq"] = *seq;
    server_.send(a.dump());
}

void RemoteListener::answer(const ViewCommand& c, const std::string& error) {
    if (!error.empty()) return refuse(c.name + ": " + error, c.seq);
    json a{{"ok", c.name}};
    if (c.seq) a["seq"] = *c.seq;
    server_.send(a.dump());
}

void RemoteListener::sendState(const SharedState& state) {
    owesState_ = false;
    if (authenticated()) server_.send(fmt::format("{{\"state\":{},\"ack\":{}}}", stateToJson(state), ack_));
}

std::vector<ViewCommand> RemoteListener::poll(const Table& table) {
    std::vector<ViewCommand> commands;
    for (LineEvent& e : server_.poll()) {
        if (e.kind == LineEvent::Kind::Connected) {
            authenticated_ = token_.empty(), owesState_ = authenticated_, ack_ = 0;
            log_("remote " + e.text + ": connected");
        } else if (e.kind == LineEvent::Kind::Closed) {
            authenticated_ = false;
            log_("remote " + e.text);
        } else if (e.kind == LineEvent::Kind::Refused) {
            if (server_.connected()) refuse(e.text);
            else log_("remote: refused: " + e.text);
        } else if (server_.connected()) {
            ViewCommand c;
            try {
                c = parseCommandLine(e.text, table);
            } catch (const InputError& x) {
                if (!authenticated_) {
                    refuse("the first line must carry the token: {\"token\": \"...\"}");
                    server_.drop();
                    break;
                }
                refuse(x.what());
                continue;
            }
            if (c.kind == ViewCommand::Kind::Token) {
                // compared in a time that does not depend on where a guess goes wrong
                unsigned char diff = c.token.size() == token_.size() ? 0 : 1;
                for (std::size_t i = 0; i < c.token.size() && i < token_.size(); ++i)
                    diff |= static_cast<unsigned char>(c.token[i] ^ token_[i]);
                if (!token_.empty() && diff != 0) {
                    refuse("wrong token");
                    server_.drop();
                    break;
                }
                if (!authenticated_) authenticated_ = true, owesState_ = true;
                continue;
            }
            if (!authenticated_) {
                refuse("the first line must carry the token: {\"token\": \"...\"}");
                server_.drop();
                break;
            }
            if (c.seq) ack_ = std::max(ack_, *c.seq);
            commands.push_back(std::move(c));
        }
    }
    return commands;
}

// ---- the driver ----

RemoteDriver::RemoteDriver(const std::string& host, int port, const std::string& token, const LineLimits& limits, Log log)
    : client_(host, port, limits), token_(token), log_(std::move(log)) {
    if (!log_) log_ = [](const std::string& s) { std::fprintf(stderr, "volumetrics view: %s\n", s.c_str()); };
    client_.send(json{{"token", token_}}.dump());  // the first line, queued until connected
}

std::string RemoteDriver::status() const {
    return fmt::format("{} {}", client_.connected() ? "driving" : "connecting to", client_.name());
}

void RemoteDriver::send(const std::string& commandJson) {
    json c = json::parse(commandJson);
    c["seq"] = ++seq_;
    client_.send(c.dump());
}

std::optional<SharedState> RemoteDriver::poll() {
    std::optional<SharedState> newest;
    for (const LineEvent& e : client_.poll()) {
        if (e.kind == LineEvent::Kind::Connected) {
            log_("remote: connected to " + e.text);
            continue;
        }
        if (e.kind != LineEvent::Kind::Line) {
            log_("remote: " + e.text);
            continue;
        }
        const json doc = json::parse(e.text, nullptr, false);
        if (doc.is_discarded() || !doc.is_object()) continue;
        if (doc.contains("error")) {
            lastError_ = doc["error"].is_string() ? doc["error"].get<std::string>() : doc["error"].dump();
            log_("remote " + client_.name() + " refused: " + lastError_);
            continue;
        }
        if (!doc.contains("state") || !doc["state"].is_object()) continue;
        if (doc.value("ack", std::uint64_t{0}) < seq_) continue;  // a change of ours is on its way: this state predates it
        try {
            newest = stateFromJson(doc["state"]);
        } catch (const json::exception& x) {
            log_(fmt::format("remote {}: a state line not understood: {}", client_.name(), x.what()));
        }
    }
    return newest;
}

std::vector<std::string> commandsFor(const SharedState& before, const SharedState& now) {
    std::vector<std::string> lines;
    if (now.mapping != before.mapping) {
        const json m = json::parse(now.mapping, nullptr, false);
        if (!m.is_discarded()) lines.push_back(json{{"command", "mapping"}, {"mapping", m}}.dump());
    }
    if (now.azimuth != before.azimuth || now.elevation != before.elevation || now.zoom != before.zoom || now.target != before.target ||
        now.projection != before.projection) {
        json c = cameraJson(now);
        c["command"] = "camera";
        lines.push_back(c.dump());
    }
    if (now.selection != before.selection) lines.push_back(json{{"command", "select"}, {"expression", now.selection}}.dump());
    return lines;
}

std::string readToken(const std::string& tokenFile) {
    std::string token;
    std::string where;
    if (!tokenFile.empty()) {
        const std::string text = readSmallInputFile(tokenFile, "a token file", 4096);
        token = text.substr(0, text.find('\n'));
        where = "--token-file " + shownText(tokenFile, 200);
    } else if (const char* env = std::getenv("VOLUMETRICS_TOKEN")) {
        token = env;
        where = "VOLUMETRICS_TOKEN";
    } else {
        return {};
    }
    while (!token.empty() && (token.back() == '\r' || token.back() == ' ' || token.back() == '\t')) token.pop_back();
    if (token.size() < 8) throw InputError(fmt::format("{}: expected a token of at least 8 characters on its first line", where));
    if (token.size() > 1024) throw InputError(fmt::format("{}: a token longer than 1024 characters", where));
    return token;
}

}  // namespace vol::viewer
