#pragma once
// The swarm's random source: xoshiro256** (Blackman and Vigna), seeded through splitmix64. Seeding is four
// multiplies, so every solve can re-seed for determinism at no cost (std::mt19937_64 re-seeds 312 words).

#include <cstdint>

namespace gs {

class SwarmRng {
public:
    explicit SwarmRng(std::uint64_t seed = 1) { seed64(seed); }

    void seed64(std::uint64_t seed)
    {
        for (std::uint64_t& s : m_s) {  // splitmix64
            seed += 0x9e3779b97f4a7c15ULL;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            s = z ^ (z >> 31);
        }
    }

    std::uint64_t next()
    {
        const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
        const std::uint64_t t = m_s[1] << 17;
        m_s[2] ^= m_s[0];
        m_s[3] ^= m_s[1];
        m_s[1] ^= m_s[2];
        m_s[0] ^= m_s[3];
        m_s[2] ^= t;
        m_s[3] = rotl(m_s[3], 45);
        return result;
    }

    /// Uniform in [0, 1), 53 random bits.
    double uniform01() { return double(next() >> 11) * 0x1.0p-53; }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t m_s[4];
};

}  // namespace gs
