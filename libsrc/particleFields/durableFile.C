#include "durableFile.H"

#include "dictionary.H"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sph
{

namespace fs = std::filesystem;

std::string lastErrorCause() { return errno != 0 ? std::strerror(errno) : "unknown cause"; }

void writeFileDurably(const fs::path& file, const std::string& content)
{
    errno = 0;
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw IOError(file.string(), 0, "", "cannot open for writing: " + lastErrorCause());
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0)
    {
        errno = 0;
        const ssize_t written = ::write(fd, data, left);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0)
        {
            const std::string cause = written == 0 ? std::string("no byte written") : lastErrorCause();
            ::close(fd);
            throw IOError(file.string(), 0, "", "cannot write: " + cause);
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    errno = 0;
    if (::fsync(fd) != 0)
    {
        const std::string cause = lastErrorCause();
        ::close(fd);
        throw IOError(file.string(), 0, "", "cannot flush to disk (fsync): " + cause);
    }
    errno = 0;
    if (::close(fd) != 0) throw IOError(file.string(), 0, "", "cannot close: " + lastErrorCause());
}

void syncFolder(const fs::path& folder)
{
    errno = 0;
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw IOError(folder.string(), 0, "", "cannot open the folder to flush it to disk: " + lastErrorCause());
    errno = 0;
    const int status = ::fsync(fd);
    const int error = errno;
    const std::string cause = lastErrorCause();
    ::close(fd);
    // Some file systems cannot fsync a folder (EINVAL): their renames are as durable as they get.
    if (status != 0 && error != EINVAL) throw IOError(folder.string(), 0, "", "cannot flush the folder to disk (fsync): " + cause);
}

} // namespace sph
