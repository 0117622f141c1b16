// dtec::serve::Server with TLS and mutual TLS, in process: a CA, a server
// certificate for localhost / 127.0.0.1 and client certificates, made with
// the openssl CLI (scripts/install-deps.sh) in a temporary directory; and
// the refusal of a non-loopback address without TLS.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "../support/message_of.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "server_fixture.hpp"

namespace dtec::serve::test {
namespace {

using grpc::StatusCode;

/// Makes, in `dir`: ca.pem (the CA the server's and the clients'
/// certificates are signed by), server.pem/key (CN localhost, SAN
/// localhost and 127.0.0.1, serverAuth), client.pem/key (clientAuth) and
/// rogue.pem/key, a client certificate of another CA (other-ca.pem).
/// Returns openssl's output when it fails, else "".
std::string make_certificates(const std::filesystem::path& dir) {
  const std::string script = R"(set -eu
key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1.key"; }
ca() {
  key "$1"
  openssl req -x509 -new -key "$1.key" -out "$1.pem" -days 30 -subj "/CN=$2" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign"
}
leaf() {  # name, issuer, CN, extensions
  key "$1"
  openssl req -new -key "$1.key" -out "$1.csr" -subj "/CN=$3"
  printf '%b\n' "$4" > "$1.ext"
  openssl x509 -req -in "$1.csr" -CA "$2.pem" -CAkey "$2.key" -CAcreateserial -days 30 \
    -extfile "$1.ext" -out "$1.pem"
}
ca ca "dtec test CA"
ca other-ca "another CA"
leaf server ca localhost "subjectAltName=DNS:localhost,IP:127.0.0.1\nbasicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyEncipherment\nextendedKeyUsage=serverAuth"
client="basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature\nextendedKeyUsage=clientAuth"
leaf client ca headsets "$client"
leaf rogue other-ca headsets "$client"
)";
  write_text(dir / "make.sh", script);
  const std::string log = (dir / "make.log").string();
  const std::string command = "cd '" + dir.string() + "' && bash make.sh > '" + log + "' 2>&1";
  if (std::system(command.c_str()) != 0) return "openssl failed:\n" + read_file(log);
  return "";
}

class TlsTest : public ServerTest {
protected:
  static void SetUpTestSuite() {
    certs_ = new dtec::test::TempDir("dtec-serve-certs");
    problem_ = new std::string(make_certificates(certs_->path()));
  }
  static void TearDownTestSuite() {
    delete certs_;
    delete problem_;
    certs_ = nullptr;
    problem_ = nullptr;
  }
  void SetUp() override {
    ServerTest::SetUp();
    ASSERT_TRUE(problem_->empty()) << *problem_;
  }

  static std::filesystem::path cert(const std::string& name) { return certs_->path() / name; }

  /// Starts a TLS server on `listen`; with `mutual`, one that requires a
  /// client certificate of ca.pem.
  void start_tls(bool mutual, const std::string& listen = "127.0.0.1:0") {
    start([&](ServerOptions& o) {
      o.listen = listen;
      o.tls_cert = cert("server.pem");
      o.tls_key = cert("server.key");
      if (mutual) o.client_ca = cert("ca.pem");
    });
  }

  /// A TLS channel to the server that trusts `roots`, with the client
  /// certificate `client` (its .pem and .key) unless empty.
  std::unique_ptr<v1::EdgeController::Stub> tls_stub(const std::string& roots,
                                                     const std::string& client = "") {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = read_file(cert(roots));
    if (!client.empty()) {
      ssl.pem_cert_chain = read_file(cert(client + ".pem"));
      ssl.pem_private_key = read_file(cert(client + ".key"));
    }
    grpc::ChannelArguments args;
    args.SetSslTargetNameOverride("localhost");
    auto channel = grpc::CreateCustomChannel("127.0.0.1:" + std::to_string(server().port()),
                                             grpc::SslCredentials(ssl), args);
    return v1::EdgeController::NewStub(channel);
  }

  /// A client that must not get through: its call fails, no session opens.
  void expect_refused(v1::EdgeController::Stub& stub, const char* who) {
    SCOPED_TRACE(who);
    const long long before = metric(server(), "dtec_sessions");
    const Opened o = open_session(stub, kTokenA, config());
    EXPECT_FALSE(o.welcome);
    EXPECT_FALSE(o.status.ok());
    EXPECT_NE(o.status.error_code(), StatusCode::UNAUTHENTICATED)  // refused by the transport
        << o.status.error_message();
    EXPECT_EQ(metric(server(), "dtec_sessions"), before);
  }

  static dtec::test::TempDir* certs_;
  static std::string* problem_;
};

dtec::test::TempDir* TlsTest::certs_ = nullptr;
std::string* TlsTest::problem_ = nullptr;

TEST_F(TlsTest, AServerWithTlsServesAClientThatTrustsItsCa) {
  start_tls(/*mutual=*/false);
  auto trusting = tls_stub("ca.pem");
  Opened o = open_session(*trusting, kTokenA, config());
  ASSERT_TRUE(o.welcome) << o.status.error_code() << " " << o.status.error_message();
  EXPECT_TRUE(decide_slots(*o.call, config(), 0, 3));
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1);
  // The token is still required over TLS.
  const Opened no_token = open_session(*trusting, "", config());
  EXPECT_EQ(no_token.status.error_code(), StatusCode::UNAUTHENTICATED);

  auto other = tls_stub("other-ca.pem");
  expect_refused(*other, "a client that trusts another CA");
  auto plain = v1::EdgeController::NewStub(local_channel(server().port()));
  expect_refused(*plain, "a client without TLS");
  EXPECT_TRUE(decide_slots(*o.call, config(), 3, 5));
}

TEST_F(TlsTest, MutualTlsServesOnlyClientsWithACertificateOfItsClientCa) {
  start_tls(/*mutual=*/true);
  auto with_cert = tls_stub("ca.pem", "client");
  Opened o = open_session(*with_cert, kTokenA, config());
  ASSERT_TRUE(o.welcome) << o.status.error_code() << " " << o.status.error_message();
  EXPECT_TRUE(decide_slots(*o.call, config(), 0, 3));

  auto rogue = tls_stub("ca.pem", "rogue");
  expect_refused(*rogue, "a client certificate of another CA");
  auto without_cert = tls_stub("ca.pem");
  expect_refused(*without_cert, "no client certificate");
  EXPECT_EQ(metric(server(), "dtec_sessions"), 1);
  EXPECT_TRUE(decide_slots(*o.call, config(), 3, 5));
}

TEST_F(TlsTest, TlsAllowsANonLoopbackAddress) {
  start_tls(/*mutual=*/false, "0.0.0.0:0");
  auto trusting = tls_stub("ca.pem");
  Opened o = open_session(*trusting, kTokenA, config());
  ASSERT_TRUE(o.welcome) << o.status.error_code() << " " << o.status.error_message();
  EXPECT_TRUE(decide_slots(*o.call, config(), 0, 2));
}

TEST_F(TlsTest, BadTransportOptionsAreInputErrors) {
  const auto message = [this](auto edit) {
    return dtec::test::message_of([&] {
      ServerOptions o = loopback_options(dir_);
      edit(o);
      Server server(config(), registry::builtin(), o);
    });
  };
  const std::string open = message([](ServerOptions& o) { o.listen = "0.0.0.0:0"; });
  EXPECT_NE(open.find("--listen 0.0.0.0:0"), std::string::npos) << open;
  EXPECT_NE(open.find("TLS is required"), std::string::npos) << open;
  const std::string lan = message([](ServerOptions& o) { o.listen = "192.0.2.1:50051"; });
  EXPECT_NE(lan.find("TLS is required"), std::string::npos) << lan;

  const std::string half = message([](ServerOptions& o) { o.tls_cert = cert("server.pem"); });
  EXPECT_NE(half.find("give both"), std::string::npos) << half;
  const std::string ca_only = message([](ServerOptions& o) { o.client_ca = cert("ca.pem"); });
  EXPECT_NE(ca_only.find("--client-ca"), std::string::npos) << ca_only;
  const std::string missing = message([](ServerOptions& o) {
    o.tls_cert = cert("no-such.pem");
    o.tls_key = cert("server.key");
  });
  EXPECT_NE(missing.find("--tls-cert"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no-such.pem"), std::string::npos) << missing;
  // None of them left the state directory locked: a server starts on it.
  start();
  Opened o = open_session(stub(), kTokenA, config());
  EXPECT_TRUE(o.welcome) << o.status.error_message();
}

}  // namespace
}  // namespace dtec::serve::test
