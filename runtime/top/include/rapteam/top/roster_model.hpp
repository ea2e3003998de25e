// The team roster: which RAPs exist, what they are, what they can do, who serves them and how much
// autonomy their proxies have. Loaded from XML (plans/schema/roster.xsd), read-only afterwards.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/source_location.hpp>
#include <rapteam/core/time.hpp>

namespace rapteam::top {

enum class RapKind { Robot, Agent, Person };
std::string_view to_string(RapKind k);

/// Adjustable autonomy (seed 003, Algorithm 2): who decides a role offer.
///   Ask:           always ask the RAP; the proxy waits for its answer.
///   Autonomous:    never ask; the proxy decides ("accept autonomously?").
///   AskThenDecide: ask the RAP; if it has not answered within `timeout`, the proxy takes control
///                  back and decides itself (transfer of control).
struct AutonomyPolicy {
  enum class Mode { Ask, Autonomous, AskThenDecide };
  Mode mode = Mode::Autonomous;
  Duration timeout = std::chrono::seconds(30);
  /// "accept autonomously?": the least capability for which the proxy accepts a free slot.
  double min_capability = 0.0;
  /// A RAP at capacity swaps a held role for an offered one only when the offer's value
  /// (capability x priority) exceeds the held role's by more than this fraction.
  double swap_margin = 0.2;
  /// Who performs a role-allocation task an allocation expert has taken (seed 003, section 4.2:
  /// the chief "may assign it to anyone, hold it, or drop it"): Ask = the RAP decides (a person
  /// picks a brigade), Autonomous = the proxy assigns the most capable free RAP itself,
  /// AskThenDecide = the RAP, and the proxy once `timeout` passes without a decision.
  Mode perform = Mode::Autonomous;
  SourceLocation where;
};

/// maxAsked (seed 003, Algorithm 3 line 11, section 5.1): how many capable RAPs a role-allocation
/// role visits before it is escalated one meta-level up.
struct MaxAsked {
  enum class Kind { Count, Percent, Infinite };
  Kind kind = Kind::Percent;
  double value = 100.0;  ///< a count, or a percentage of the capable RAPs

  static MaxAsked count(int n) { return {Kind::Count, static_cast<double>(n)}; }
  static MaxAsked percent(double p) { return {Kind::Percent, p}; }
  static MaxAsked infinite() { return {Kind::Infinite, 0.0}; }

  /// "3", "50%", "infinite"; parse() accepts the same forms (and "inf", "∞"): a whole count up
  /// to INT_MAX, a percentage from 0% to 100%, or infinite; anything else is empty.
  std::string str() const;
  static std::optional<MaxAsked> parse(std::string_view text);
};

/// The parameters of the STEAM communication rule (communicate?, seed 003 Algorithm 1): a fact is
/// sent when  p_unknown x cost_of_miscoordination  >  recipients x cost_of_message.
struct CommunicationPolicy {
  double cost_of_message = 1.0;
  double cost_of_miscoordination = 20.0;  ///< what the team loses if the fact is not known
  double p_unknown = 1.0;                 ///< the chance a teammate does not know it yet
};

/// <Team Name="Response Team">: a team plans are written for, with its allocation and
/// communication parameters.
struct TeamSpec {
  std::string name;
  MaxAsked max_asked;
  std::size_t max_meta_level = 2;  ///< role-allocation roles escalate at most this many levels
  Duration recirculation_delay = std::chrono::seconds(1);  ///< maxAsked = infinite: between rounds
  CommunicationPolicy communication;
  SourceLocation where;
};

/// <Endpoint Host="127.0.0.1" Port="7001"/> in a <Rap>: where its proxy listens for its
/// teammates over direct TCP (`rapteam proxy --transport tcp`).
struct EndpointSpec {
  std::string host = "127.0.0.1";  ///< loopback unless the roster says otherwise
  std::uint16_t port = 0;          ///< 1 to 65535
  SourceLocation where;
};

/// <Broker Host="127.0.0.1" Port="1883" Prefix="rapteam" CaFile="ca.crt"/> in the <Roster>: the
/// MQTT broker a team talks through (`rapteam proxy --transport mqtt`). Each proxy's inbox is the
/// topic PREFIX/PROXY-ID; its user name and password are in its own <Credentials File="..."/>.
struct BrokerSpec {
  std::string host = "127.0.0.1";  ///< loopback unless the roster says otherwise
  std::uint16_t port = 1883;       ///< 1 to 65535; MQTT's own port by default
  std::string prefix = "rapteam";  ///< the team's topics are under it; no '+', '#' or empty level
  /// The CA certificate (PEM) the broker's certificate must be signed by: TLS to the broker when
  /// given, plain MQTT when empty. A relative path is taken from the roster file's folder.
  std::string ca_file;
  SourceLocation where;
};

/// <RemoteRap Host="127.0.0.1" Port="7601" KeyFile="brigade-1.key" Grace="30"/> in a <Rap>: the
/// RAP is a program of its own that connects to its proxy over the RAP protocol
/// (interfaces/rap-protocol.md) at Host:Port (and over WebSocket at WebSocketHost:WebSocketPort),
/// with the key in KeyFile.
struct RemoteRapSpec {
  std::string host = "127.0.0.1";  ///< loopback unless the roster says otherwise
  std::uint16_t port = 0;          ///< 0: a port the system picks (logged); else 1 to 65535
  /// The file whose first line is the RAP's key; a relative path is taken from the roster file's
  /// folder.
  std::string key_file;
  /// How long a disconnected RAP's roles are held for it to reconnect before they go back to
  /// allocation.
  Duration grace = std::chrono::seconds(30);
  /// The same protocol over WebSocket (browser clients) on websocket_host:websocket_port: none
  /// unless the roster gives WebSocketPort (0: a port the system picks, logged).
  std::optional<std::uint16_t> websocket_port;
  std::string websocket_host = "127.0.0.1";
  /// A connection that has not said hello this long after it was accepted is closed.
  Duration hello_deadline = std::chrono::seconds(5);
  /// Connections accepted and not yet welcomed, at most; one more is closed at once.
  std::size_t max_awaiting_hello = 8;
  /// The welcomed connection counts as silent once nothing came from it for this long; a hello
  /// with the right key then replaces it rather than being refused (a half-open connection must
  /// not keep its RAP out).
  Duration silent_after = std::chrono::seconds(10);
  SourceLocation where;
};

/// <Rap Id="brigade-1" Kind="agent" Adapter="rescue.brigade" Capacity="1">.
struct RapSpec {
  std::string id;
  RapKind kind = RapKind::Agent;
  std::string adapter;  ///< the name the adapter registered under
  std::map<std::string, double, std::less<>> capabilities;  ///< capability -> [0, 1]
  std::size_t capacity = 1;                                 ///< domain roles held at once
  AutonomyPolicy autonomy;
  bool allocation_expert = false;  ///< may take role-allocation roles (a fire chief)
  std::vector<std::string> teams;  ///< the teams it belongs to
  std::map<std::string, std::string, std::less<>> parameters;  ///< adapter settings, as written
  /// Where each <Parameter> is written (absent for a RapSpec made in code).
  std::map<std::string, SourceLocation, std::less<>> parameter_where;
  /// Where each <Capability> is written (absent for a RapSpec made in code).
  std::map<std::string, SourceLocation, std::less<>> capability_where;
  /// Where its proxy listens over TCP (<Endpoint>); empty: loopback on a port the transport picks.
  std::optional<EndpointSpec> endpoint;
  /// <Credentials File="..."/>: the file with its proxy's MQTT user name and password (first line
  /// the user, second the password), relative paths from the roster file's folder; empty: none.
  std::string credentials_file;
  /// <Web TokenFile="..."/>: the file whose first line is the token a person signs in to this
  /// RAP's pages with (interfaces/web-api.md); a relative path is taken from the roster file's
  /// folder; empty: none (the program generates one or is given one). Read where it is used
  /// (web::read_token_file), never logged.
  std::string web_token_file;
  /// Where <Web> is written (for errors about its file).
  SourceLocation web_where;
  /// <RemoteRap>: the RAP connects over the RAP protocol; empty: its adapter is in the process.
  std::optional<RemoteRapSpec> remote;
  SourceLocation where;

  /// c_i for a capability name, from the roster alone (0 when absent).
  double capability(std::string_view name) const;
};

/// The whole roster. Immutable once loaded; shared by every proxy of a process.
class Roster {
 public:
  Roster() = default;
  Roster(std::vector<TeamSpec> teams, std::vector<RapSpec> raps,
         std::optional<BrokerSpec> broker = std::nullopt);

  const std::vector<TeamSpec>& teams() const { return teams_; }
  const std::vector<RapSpec>& raps() const { return raps_; }
  /// The team's MQTT broker (<Broker>), if the roster names one.
  const std::optional<BrokerSpec>& broker() const { return broker_; }
  const TeamSpec* find_team(std::string_view name) const;
  const RapSpec* find_rap(std::string_view id) const;
  /// The index of a RAP in raps(), the order it was written in.
  std::optional<std::size_t> rap_index(std::string_view id) const;
  /// The members of a team, as indexes into raps(), in roster order.
  const std::vector<std::size_t>& members(std::string_view team) const;

 private:
  std::vector<TeamSpec> teams_;
  std::vector<RapSpec> raps_;
  std::optional<BrokerSpec> broker_;
  std::map<std::string, std::size_t, std::less<>> team_by_name_;
  std::map<std::string, std::size_t, std::less<>> rap_by_id_;
  std::map<std::string, std::vector<std::size_t>, std::less<>> members_;
};

}  // namespace rapteam::top
