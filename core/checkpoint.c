/*
 * checkpoint.c -- restart files: the full state of a run, so a resumed run continues
 * bitwise as if it had never stopped.
 *
 * Contents: every allocated per-particle array of the field table (sim.c, walked with
 * sim_field_at, so arrays added there later are included without change here) over the real
 * particles [0, n), and the integrator's scalar state (ckpt_scalars: time, step, dt, ...).
 * Ghosts, the cell list and the pair records are rebuilt from these at every step, so they
 * are not stored; only the coupling's drag pairs live from one step into the next kick: they are
 * rebuilt on reading from the densities of the last rate evaluation (rho_rates, a field).  A
 * caller string (`meta`, e.g. the config hash) rides along.
 *
 * Format (native byte order and sizes, refused on another machine's): "SPHCKPT1", version,
 * a byte-order mark, n, meta, then named records (key, element size, count, bytes) for the
 * scalars and the fields, and an FNV-1a hash of all preceding bytes (catches truncation).
 * Written to PATH.tmp (created anew, never through a symbolic link: file_create.c) and flushed
 * to disk; then the checkpoint at PATH, if any, is renamed to PATH.prev and PATH.tmp to PATH.
 * The last two checkpoints are kept, so one damaged after it was written (a disk error, a
 * truncated copy) still leaves the one before; a kill between the two renames leaves PATH.prev
 * alone, which a resumed run then uses (engine/simulation.py, choose_checkpoint).
 * sph_checkpoint_verify reads a file through without a simulation and says what is wrong.
 */
#define _POSIX_C_SOURCE 200809L /* fsync, fileno */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "sim.h"
#include "file_create.h"
#include "emitter.h"
#include "open_boundary.h"
#include "rigid_body.h"
#include "probes.h"

#define CKPT_MAGIC "SPHCKPT1"
#define CKPT_VERSION 1u
#define CKPT_BOM 0x01020304u
#define CKPT_KEY_MAX 64
#define CKPT_HASH0 14695981039346656037ull /* FNV-1a offset basis */

/* Integrator state outside the particle arrays; add new scalar state here. */
struct ckpt_scalar { const char *key; void *ptr; size_t size; };

static int ckpt_scalars(struct sim *s, struct ckpt_scalar *c)
{
    int k = 0;
#define S(m) c[k++] = (struct ckpt_scalar){ #m, &s->m, sizeof s->m }
    S(t); S(dt); S(dt_prev); S(step); S(max_rho_err); S(max_speed); S(max_accel); S(next_id);
    S(energy0); S(energy_scale);
#undef S
    /* emitters (travel, counts), outflows (counts) and bodies (displacement): whole structs,
     * their set-up part is identical in a resumed run of the same config */
    if (s->par.n_emitters > 0)
        c[k++] = (struct ckpt_scalar){ "emitters", s->emitters, (size_t)s->par.n_emitters * sizeof *s->emitters };
    if (s->par.n_outflows > 0)
        c[k++] = (struct ckpt_scalar){ "outflows", s->outflows, (size_t)s->par.n_outflows * sizeof *s->outflows };
    if (s->par.n_open_boundaries > 0) /* open boundaries (counts) */
        c[k++] = (struct ckpt_scalar){ "open_boundaries", s->open,
                                       (size_t)s->par.n_open_boundaries * sizeof *s->open };
    if (s->par.n_bodies > 0)
        c[k++] = (struct ckpt_scalar){ "bodies", s->bodies, (size_t)s->par.n_bodies * sizeof *s->bodies };
    if (s->probe_acc) /* time-averaged probes: the sums of the interval in progress */
        c[k++] = (struct ckpt_scalar){ "probe_acc", s->probe_acc, 2 * (size_t)s->n_probe * PROBE_NQ * sizeof *s->probe_acc };
    return k;
}
#define CKPT_SCALAR_MAX 16

/* Writer/reader with a running FNV-1a hash of every byte. */
struct ckpt_io { FILE *f; uint64_t hash; int bad; };

static void hash_bytes(struct ckpt_io *io, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) io->hash = (io->hash ^ b[i]) * 1099511628211ull;
}

static void put(struct ckpt_io *io, const void *p, size_t n)
{
    if (io->bad || (n && fwrite(p, 1, n, io->f) != n)) { io->bad = 1; return; }
    hash_bytes(io, p, n);
}

static void get(struct ckpt_io *io, void *p, size_t n)
{
    if (io->bad || (n && fread(p, 1, n, io->f) != n)) { io->bad = 1; memset(p, 0, n); return; }
    hash_bytes(io, p, n);
}

static void put_record(struct ckpt_io *io, const char *key, uint32_t size, int64_t count, const void *data)
{
    uint16_t kl = (uint16_t)strlen(key);
    put(io, &kl, sizeof kl);
    put(io, key, kl);
    put(io, &size, sizeof size);
    put(io, &count, sizeof count);
    put(io, data, (size_t)size * (size_t)count);
}

static int n_allocated(struct sim *s)
{
    struct sim_field f;
    int m = 0;
    for (int k = 0; sim_field_at(s, k, &f); k++) m += *f.ptr != NULL;
    return m;
}

static void write_body(struct sim *s, struct ckpt_io *io, const char *meta)
{
    uint32_t version = CKPT_VERSION, bom = CKPT_BOM, ml = (uint32_t)strlen(meta);
    int64_t n = s->n;
    put(io, CKPT_MAGIC, 8);
    put(io, &version, sizeof version);
    put(io, &bom, sizeof bom);
    put(io, &n, sizeof n);
    put(io, &ml, sizeof ml);
    put(io, meta, ml);
    struct ckpt_scalar c[CKPT_SCALAR_MAX];
    uint32_t nc = (uint32_t)ckpt_scalars(s, c), nf = (uint32_t)n_allocated(s);
    put(io, &nc, sizeof nc);
    for (uint32_t k = 0; k < nc; k++) put_record(io, c[k].key, (uint32_t)c[k].size, 1, c[k].ptr);
    put(io, &nf, sizeof nf);
    struct sim_field f;
    for (int k = 0; sim_field_at(s, k, &f); k++)
        if (*f.ptr) put_record(io, f.key, (uint32_t)f.size, n, *f.ptr);
    uint64_t h = io->hash;
    put(io, &h, sizeof h);
}

int sph_checkpoint_write(struct sim *s, const char *path, const char *meta)
{
    const char *fn = "sph_checkpoint_write";
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "%s: call sph_prepare first", fn);
    if (!path || !*path || strlen(path) > 1000) return sim_error(s, SPH_EINVAL, "%s: bad path", fn);
    char tmp[1024];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    struct ckpt_io io = { file_create_new(tmp), CKPT_HASH0, 0 };
    if (!io.f) return sim_error(s, SPH_EIO, "%s: cannot create '%s': %s", fn, tmp, strerror(errno));
    write_body(s, &io, meta ? meta : "");
    if (fflush(io.f) || fsync(fileno(io.f))) io.bad = 1;
    if (fclose(io.f)) io.bad = 1;
    if (io.bad) {
        remove(tmp);
        return sim_error(s, SPH_EIO, "%s: writing '%s' failed", fn, tmp);
    }
    char prev[1024];
    snprintf(prev, sizeof prev, "%s.prev", path);
    if (rename(path, prev) && errno != ENOENT) {
        remove(tmp);
        return sim_error(s, SPH_EIO, "%s: cannot rename '%s' to '%s': %s", fn, path, prev, strerror(errno));
    }
    if (rename(tmp, path)) {
        remove(tmp);
        return sim_error(s, SPH_EIO, "%s: cannot rename '%s' to '%s': %s", fn, tmp, path, strerror(errno));
    }
    return 0;
}

/* Read one record header; the key into key[CKPT_KEY_MAX]. */
static int get_record_head(struct ckpt_io *io, char *key, uint32_t *size, int64_t *count)
{
    uint16_t kl = 0;
    get(io, &kl, sizeof kl);
    if (io->bad || kl >= CKPT_KEY_MAX) return -1;
    get(io, key, kl);
    key[kl] = '\0';
    get(io, size, sizeof *size);
    get(io, count, sizeof *count);
    return io->bad ? -1 : 0;
}

static int read_scalars(struct sim *s, struct ckpt_io *io, const char *path)
{
    struct ckpt_scalar c[CKPT_SCALAR_MAX];
    int nc = ckpt_scalars(s, c);
    uint32_t m = 0;
    get(io, &m, sizeof m);
    for (uint32_t r = 0; r < m && !io->bad; r++) {
        char key[CKPT_KEY_MAX];
        uint32_t size;
        int64_t count;
        if (get_record_head(io, key, &size, &count)) break;
        int k = 0;
        while (k < nc && strcmp(c[k].key, key)) k++;
        if (k == nc || size != c[k].size || count != 1)
            return sim_error(s, SPH_EINVAL, "sph_checkpoint_read: '%s': scalar '%s' (size %u) is not part of this "
                             "engine's state", path, key, size);
        get(io, c[k].ptr, size);
    }
    if (m != (uint32_t)nc && !io->bad)
        return sim_error(s, SPH_EINVAL, "sph_checkpoint_read: '%s' holds %u scalars, the engine has %d", path, m, nc);
    return 0;
}

static int find_key(struct sim *s, const char *key, struct sim_field *out)
{
    for (int k = 0; sim_field_at(s, k, out); k++)
        if (!strcmp(out->key, key)) return 1;
    return 0;
}

static int read_fields(struct sim *s, struct ckpt_io *io, const char *path, int64_t n)
{
    const char *fn = "sph_checkpoint_read";
    uint32_t m = 0;
    get(io, &m, sizeof m);
    int want = n_allocated(s);
    if (!io->bad && m != (uint32_t)want)
        return sim_error(s, SPH_EINVAL, "%s: '%s' holds %u particle arrays, this scene allocates %d (another "
                         "scene or engine version?)", fn, path, m, want);
    for (uint32_t r = 0; r < m && !io->bad; r++) {
        char key[CKPT_KEY_MAX];
        uint32_t size;
        int64_t count;
        struct sim_field f;
        if (get_record_head(io, key, &size, &count)) break;
        if (!find_key(s, key, &f) || !*f.ptr || size != f.size || count != n)
            return sim_error(s, SPH_EINVAL, "%s: '%s': array '%s' (size %u, %lld values) does not fit this scene",
                             fn, path, key, size, (long long)count);
        get(io, *f.ptr, (size_t)size * (size_t)n);
    }
    return 0;
}

/* Particle counts by kind after the arrays were replaced. */
static void recount(struct sim *s)
{
    s->n_fluid = s->n_soil = 0;
    for (long i = 0; i < s->n; i++) {
        s->n_fluid += s->type[i] == SPH_FLUID;
        s->n_soil += s->type[i] == SPH_SOIL;
    }
}

/* The header (magic, version, byte-order mark, particle count n, meta length ml): NULL when it
 * is sound, else what is wrong with it. */
static const char *get_header(struct ckpt_io *io, int64_t *n, uint32_t *ml)
{
    char magic[8];
    uint32_t version = 0, bom = 0;
    get(io, magic, 8);
    get(io, &version, sizeof version);
    get(io, &bom, sizeof bom);
    if (io->bad) return "is truncated (shorter than its header)";
    if (memcmp(magic, CKPT_MAGIC, 8)) return "is not a checkpoint (its first bytes are not " CKPT_MAGIC ")";
    if (version != CKPT_VERSION || bom != CKPT_BOM) return "was written by another engine version or machine";
    get(io, n, sizeof *n);
    get(io, ml, sizeof *ml);
    if (io->bad) return "is truncated (shorter than its header)";
    if (*n <= 0 || *n > 1000000000LL || *ml > (1u << 20)) return "is corrupt (a bad header)";
    return NULL;
}

static int read_body(struct sim *s, struct ckpt_io *io, const char *path, char *meta, long meta_cap)
{
    const char *fn = "sph_checkpoint_read";
    uint32_t ml = 0;
    int64_t n = 0;
    const char *why = get_header(io, &n, &ml);
    if (why) return sim_error(s, SPH_EINVAL, "%s: '%s' %s", fn, path, why);
    if ((long)ml >= meta_cap)
        return sim_error(s, SPH_EINVAL, "%s: '%s': its meta string of %u bytes is longer than %ld", fn, path, ml,
                         meta_cap - 1);
    get(io, meta, ml);
    meta[ml] = '\0';
    int rc = sim_reserve(s, (long)n);
    if (rc) return rc;
    s->n = (long)n;
    if ((rc = read_scalars(s, io, path)) || (rc = read_fields(s, io, path, n))) return rc;
    uint64_t want = io->hash, got = 0;
    get(io, &got, sizeof got);
    if (io->bad || got != want) return sim_error(s, SPH_EINVAL, "%s: '%s' is truncated or corrupt", fn, path);
    recount(s);
    return sim_restore_coupling(s); /* the drag pair state the next kick uses */
}

/* Read and hash n bytes without keeping them. */
static void skip(struct ckpt_io *io, uint64_t n)
{
    unsigned char buf[1 << 16];
    while (n > 0 && !io->bad) {
        size_t k = n < sizeof buf ? (size_t)n : sizeof buf;
        get(io, buf, k);
        n -= k;
    }
}

/* The structure and the hash of a whole checkpoint file; NULL if sound, else what is wrong. */
static const char *verify_body(struct ckpt_io *io)
{
    uint32_t ml = 0;
    int64_t n = 0;
    const char *why = get_header(io, &n, &ml);
    if (why) return why;
    skip(io, ml);
    for (int part = 0; part < 2 && !io->bad; part++) { /* the scalar records, then the arrays */
        uint32_t m = 0;
        get(io, &m, sizeof m);
        for (uint32_t r = 0; r < m && !io->bad; r++) {
            char key[CKPT_KEY_MAX];
            uint32_t size;
            int64_t count;
            if (get_record_head(io, key, &size, &count))
                return io->bad ? "is truncated (it ends inside its data)" : "is corrupt (a bad record header)";
            if (count < 0 || (part == 1 && count != n)) return "is corrupt (a bad record header)";
            skip(io, (uint64_t)size * (uint64_t)count);
        }
    }
    uint64_t want = io->hash, got = 0;
    get(io, &got, sizeof got);
    if (io->bad) return "is truncated (it ends inside its data)";
    if (got != want) return "is corrupt (its checksum does not match its contents)";
    if (fgetc(io->f) != EOF) return "is corrupt (bytes after its end)";
    return NULL;
}

int sph_checkpoint_verify(const char *path, char *why, long why_cap)
{
    if (!path || !why || why_cap < 1) return SPH_EINVAL;
    struct ckpt_io io = { fopen(path, "rb"), CKPT_HASH0, 0 };
    if (!io.f) {
        snprintf(why, (size_t)why_cap, "cannot be opened: %s", strerror(errno));
        return SPH_EIO;
    }
    const char *bad = verify_body(&io);
    fclose(io.f);
    snprintf(why, (size_t)why_cap, "%s", bad ? bad : "");
    return bad ? SPH_EINVAL : 0;
}

int sph_checkpoint_meta(const char *path, char *meta, long meta_cap)
{
    if (!path || !meta || meta_cap < 1) return SPH_EINVAL;
    FILE *f = fopen(path, "rb");
    if (!f) return SPH_EIO;
    char magic[8];
    uint32_t version = 0, bom = 0, ml = 0;
    int64_t n = 0;
    int ok = fread(magic, 8, 1, f) == 1 && fread(&version, sizeof version, 1, f) == 1 &&
             fread(&bom, sizeof bom, 1, f) == 1 && fread(&n, sizeof n, 1, f) == 1 && fread(&ml, sizeof ml, 1, f) == 1 &&
             !memcmp(magic, CKPT_MAGIC, 8) && version == CKPT_VERSION && bom == CKPT_BOM && (long)ml < meta_cap &&
             (ml == 0 || fread(meta, ml, 1, f) == 1);
    fclose(f);
    if (!ok) return SPH_EINVAL;
    meta[ml] = '\0';
    return 0;
}

int sph_checkpoint_read(struct sim *s, const char *path, char *meta, long meta_cap)
{
    const char *fn = "sph_checkpoint_read";
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "%s: prepare the same scene first", fn);
    if (!meta || meta_cap < 1) return sim_error(s, SPH_EINVAL, "%s: no buffer for the meta string", fn);
    struct ckpt_io io = { fopen(path, "rb"), CKPT_HASH0, 0 };
    if (!io.f) return sim_error(s, SPH_EIO, "%s: cannot open '%s'", fn, path);
    int rc = read_body(s, &io, path, meta, meta_cap);
    fclose(io.f);
    /* a failed read may have replaced part of the state: the run must not go on */
    if (rc) s->prepared = 0;
    return rc;
}
