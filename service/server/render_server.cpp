#include "server/render_server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server.h>
#include <grpcpp/server_builder.h>

#include <climits>
#include <mutex>
#include <stdexcept>

#include "server/bearer_token.h"
#include "server/render_service.h"
#include "server/text_file.h"

namespace spectra::service {

class RenderServer::Impl {
 public:
  Impl(JobManager& jobs, std::shared_ptr<const BearerToken> token) : service(jobs, token), token(token) {}
  RenderServiceImpl service;
  std::shared_ptr<const BearerToken> token;  // null: no authentication (loopback only)
  std::unique_ptr<grpc::Server> server;
  std::once_flag shutdown_once;
};

RenderServer::RenderServer(ServerOptions options) : options_(std::move(options)) {
  if (!options_.token_file.empty()) {
    token_ = trim_space(read_whole_file(options_.token_file, "token file"));
    if (token_.empty()) throw std::invalid_argument("the token file '" + options_.token_file + "' is empty");
  }
  if (!is_loopback_address(options_.listen) && token_.empty())
    throw std::invalid_argument("listening on '" + options_.listen +
                                "' (not a loopback address) requires --token-file");
  address_ = resolve_listen_address(options_.listen);
  if (options_.tls_cert.empty() != options_.tls_key.empty())
    throw std::invalid_argument("--tls-cert and --tls-key go together");
  jobs_ = std::make_unique<JobManager>(options_.jobs);
  impl_ = std::make_unique<Impl>(*jobs_, token_.empty() ? nullptr : std::make_shared<BearerToken>(token_));
}

RenderServer::~RenderServer() { shutdown(); }

std::string RenderServer::address() const { return address_.to_string(); }

void RenderServer::start() {
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  std::shared_ptr<grpc::ServerCredentials> creds;
  if (!options_.tls_cert.empty()) {
    grpc::SslServerCredentialsOptions ssl;
    ssl.pem_key_cert_pairs.push_back(
        {read_whole_file(options_.tls_key, "TLS key"), read_whole_file(options_.tls_cert, "TLS certificate")});
    creds = grpc::SslServerCredentials(ssl);
  } else {
    creds = grpc::InsecureServerCredentials();
  }
  grpc::ServerBuilder builder;
  if (impl_->token) {
    std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
    interceptors.push_back(token_interceptor_factory(impl_->token));
    builder.experimental().SetInterceptorCreators(std::move(interceptors));
  }
  builder.AddListeningPort(address_.to_string(), creds, &port_);
  // With SO_REUSEPORT gRPC opens a second socket per poller, which for port 0 is bound to a
  // different port that nobody is told about; and another process could share our port.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.RegisterService(&impl_->service);
  // gRPC refuses a larger message itself, before any handler runs, with its generic "Received
  // message larger than max". Room beyond the limit lets our own check refuse a request that is
  // up to 64 MiB (or the limit itself, if larger) too big with a message naming
  // --max-request-bytes; the room costs memory only to a request that is that big.
  const uint64_t limit = options_.jobs.limits.max_request_bytes;
  const uint64_t max_message = limit + std::max<uint64_t>(limit, 64ull << 20);
  builder.SetMaxReceiveMessageSize(int(std::min<uint64_t>(max_message, INT_MAX)));
  impl_->server = builder.BuildAndStart();
  if (!impl_->server || port_ == 0)
    throw std::runtime_error("cannot listen on '" + address_.to_string() + "'");
  address_.port = port_;
  if (auto* health = impl_->server->GetHealthCheckService()) {
    health->SetServingStatus("spectra.v1.RenderService", true);
    health->SetServingStatus(true);
  }
}

void RenderServer::shutdown() {
  if (!impl_) return;
  std::call_once(impl_->shutdown_once, [this] {
    if (impl_->server)
      if (auto* health = impl_->server->GetHealthCheckService()) health->SetServingStatus(false);
    // Jobs first: their watchers receive the final events and their streams end.
    jobs_->shutdown();
    if (impl_->server) impl_->server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  });
}

void RenderServer::wait() {
  if (impl_ && impl_->server) impl_->server->Wait();
}

}  // namespace spectra::service
