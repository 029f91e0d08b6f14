// A loopback HTTP/1.1 server for tests: listens on 127.0.0.1 at a free port, answers each
// request through a handler, and records the requests so tests can check their shape. One
// request per connection, served one at a time on its own thread. Never leaves the machine.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace sb::test {

struct ReceivedRequest {
    std::string method;
    std::string target;                          // "/v1/chat/completions"
    std::map<std::string, std::string> headers;  // names in lower case
    std::string body;
};

struct Reply {
    int status = 200;
    std::vector<std::pair<std::string, std::string>> headers;
    std::string body;
    bool hang = false;  // send nothing and keep the connection open until the server stops
    int dripMs = 0;     // > 0: send the answer one byte at a time, this many ms apart
    // Close the connection after this many bytes of the answer (head included); the head still
    // announces the whole body.
    std::size_t closeAfter = std::string::npos;
};

inline Reply jsonReply(int status, std::string body) {
    return {status, {{"Content-Type", "application/json"}}, std::move(body), false};
}

class HttpTestServer {
public:
    using Handler = std::function<Reply(const ReceivedRequest&)>;

    explicit HttpTestServer(Handler handler) : handler_(std::move(handler)) {
        listen_ = ::socket(AF_INET, SOCK_STREAM, 0);
        if (listen_ < 0) throw std::runtime_error("test server: socket() failed");
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        addr.sin_port = 0;  // the kernel picks a free port
        socklen_t len = sizeof addr;
        if (::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
            ::listen(listen_, 8) != 0 ||
            ::getsockname(listen_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
            ::close(listen_);
            throw std::runtime_error("test server: cannot listen on 127.0.0.1");
        }
        port_ = ntohs(addr.sin_port);
        thread_ = std::thread([this] { serve(); });
    }

    ~HttpTestServer() {
        stop_ = true;
        thread_.join();
        ::close(listen_);
    }

    HttpTestServer(const HttpTestServer&) = delete;
    HttpTestServer& operator=(const HttpTestServer&) = delete;

    int port() const { return port_; }
    std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }

    std::vector<ReceivedRequest> requests() const {
        std::lock_guard lock(mutex_);
        return requests_;
    }

private:
    // Waits up to 50 ms for fd to become readable, so the loops notice stop_ promptly.
    static bool readable(int fd) {
        pollfd p{fd, POLLIN, 0};
        return ::poll(&p, 1, 50) > 0;
    }

    void serve() {
        while (!stop_) {
            if (!readable(listen_)) continue;
            const int client = ::accept(listen_, nullptr, nullptr);
            if (client < 0) continue;
            handle(client);
            ::close(client);
        }
    }

    // Reads until the headers and Content-Length bytes of body are in; false if the client
    // went away or the server is stopping.
    bool readRequest(int client, ReceivedRequest& request) {
        std::string data;
        size_t headerEnd = std::string::npos;
        size_t contentLength = 0;
        while (!stop_) {
            if (headerEnd == std::string::npos) {
                headerEnd = data.find("\r\n\r\n");
                if (headerEnd != std::string::npos) {
                    parseHead(data.substr(0, headerEnd), request);
                    const auto it = request.headers.find("content-length");
                    if (it != request.headers.end()) contentLength = std::stoul(it->second);
                }
            }
            if (headerEnd != std::string::npos && data.size() >= headerEnd + 4 + contentLength) {
                request.body = data.substr(headerEnd + 4, contentLength);
                return true;
            }
            if (!readable(client)) continue;
            char buffer[65536];
            const ssize_t n = ::recv(client, buffer, sizeof buffer, 0);
            if (n <= 0) return false;
            data.append(buffer, static_cast<size_t>(n));
        }
        return false;
    }

    static void parseHead(const std::string& head, ReceivedRequest& request) {
        size_t lineEnd = head.find("\r\n");
        const std::string first = head.substr(0, lineEnd);
        const size_t space1 = first.find(' ');
        const size_t space2 = first.find(' ', space1 + 1);
        request.method = first.substr(0, space1);
        request.target = first.substr(space1 + 1, space2 - space1 - 1);
        while (lineEnd != std::string::npos) {
            const size_t start = lineEnd + 2;
            lineEnd = head.find("\r\n", start);
            const std::string line = head.substr(start, lineEnd - start);
            const size_t colon = line.find(':');
            if (colon == std::string::npos) continue;
            std::string name = line.substr(0, colon);
            for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            const size_t value = line.find_first_not_of(' ', colon + 1);
            request.headers[name] = value == std::string::npos ? "" : line.substr(value);
        }
    }

    void handle(int client) {
        ReceivedRequest request;
        if (!readRequest(client, request)) return;
        {
            std::lock_guard lock(mutex_);
            requests_.push_back(request);
        }
        const Reply reply = handler_(request);
        if (reply.hang) {
            // Until the client gives up (recv sees the close) or the server stops.
            char byte;
            while (!stop_) {
                if (readable(client) && ::recv(client, &byte, 1, 0) <= 0) return;
            }
            return;
        }
        std::string out = "HTTP/1.1 " + std::to_string(reply.status) + " Test\r\n";
        for (const auto& [name, value] : reply.headers) out += name + ": " + value + "\r\n";
        out += "Content-Length: " + std::to_string(reply.body.size()) + "\r\n";
        out += "Connection: close\r\n\r\n" + reply.body;
        const size_t end = std::min(out.size(), reply.closeAfter);
        for (size_t sent = 0; sent < end && !stop_;) {
            const size_t chunk = reply.dripMs > 0 ? 1 : end - sent;
            const ssize_t n = ::send(client, out.data() + sent, chunk, MSG_NOSIGNAL);
            if (n <= 0) return;
            sent += static_cast<size_t>(n);
            if (reply.dripMs > 0)
                std::this_thread::sleep_for(std::chrono::milliseconds(reply.dripMs));
        }
    }

    Handler handler_;
    int listen_ = -1;
    int port_ = 0;
    std::atomic<bool> stop_{false};
    mutable std::mutex mutex_;
    std::vector<ReceivedRequest> requests_;
    std::thread thread_;
};

// Base64 decoding for checking the images a client sent; empty on malformed input.
inline std::string base64Decode(const std::string& text) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    if (text.size() % 4 != 0) return {};
    std::string out;
    for (size_t i = 0; i < text.size(); i += 4) {
        int v[4];
        for (int k = 0; k < 4; ++k) {
            v[k] = text[i + k] == '=' ? 0 : value(text[i + k]);
            if (v[k] < 0) return {};
        }
        const unsigned n = static_cast<unsigned>(v[0] << 18 | v[1] << 12 | v[2] << 6 | v[3]);
        out += static_cast<char>(n >> 16 & 255);
        if (text[i + 2] != '=') out += static_cast<char>(n >> 8 & 255);
        if (text[i + 3] != '=') out += static_cast<char>(n & 255);
    }
    return out;
}

}  // namespace sb::test
