using System;
using System.IO;
using System.IO.Compression;
using System.Text;

namespace Rill.Sph.Host.Cli
{
    /// <summary>An RGB image written as PNG (ISO/IEC 15948): one IDAT of zlib data, filter 0 on every row.</summary>
    public sealed class PngImage
    {
        public readonly int Width, Height;
        readonly byte[] rgb;

        public PngImage(int width, int height, (byte r, byte g, byte b) background)
        {
            Width = width;
            Height = height;
            rgb = new byte[width * height * 3];
            for (int i = 0; i < width * height; i++)
            {
                rgb[3 * i] = background.r;
                rgb[3 * i + 1] = background.g;
                rgb[3 * i + 2] = background.b;
            }
        }

        /// <summary>An image from RGBA bytes, row 0 at the top; alpha is dropped.</summary>
        public static PngImage FromRgba(int width, int height, byte[] rgba)
        {
            var image = new PngImage(width, height, (0, 0, 0));
            for (int i = 0; i < width * height; i++)
            {
                image.rgb[3 * i] = rgba[4 * i];
                image.rgb[3 * i + 1] = rgba[4 * i + 1];
                image.rgb[3 * i + 2] = rgba[4 * i + 2];
            }
            return image;
        }

        public (byte r, byte g, byte b) Get(int x, int y)
        {
            int i = 3 * (y * Width + x);
            return (rgb[i], rgb[i + 1], rgb[i + 2]);
        }

        public void Set(int x, int y, (byte r, byte g, byte b) c)
        {
            if ((uint)x >= Width || (uint)y >= Height) return;
            int i = 3 * (y * Width + x);
            rgb[i] = c.r;
            rgb[i + 1] = c.g;
            rgb[i + 2] = c.b;
        }

        /// <param name="fast">quicker, larger files: for frames that are only passed on to an encoder</param>
        public void Save(string path, bool fast = false)
        {
            var raw = new MemoryStream();
            using (var z = new ZLibStream(raw, fast ? CompressionLevel.Fastest : CompressionLevel.Optimal, leaveOpen: true))
                for (int y = 0; y < Height; y++)
                {
                    z.WriteByte(0);
                    z.Write(rgb, y * Width * 3, Width * 3);
                }

            using var file = File.Create(path);
            file.Write(new byte[] { 0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A });
            var header = new byte[13];
            WriteBigEndian(header, 0, (uint)Width);
            WriteBigEndian(header, 4, (uint)Height);
            header[8] = 8;   // bits per channel
            header[9] = 2;   // truecolour
            Chunk(file, "IHDR", header);
            Chunk(file, "IDAT", raw.ToArray());
            Chunk(file, "IEND", Array.Empty<byte>());
        }

        static void Chunk(Stream s, string type, byte[] data)
        {
            var length = new byte[4];
            WriteBigEndian(length, 0, (uint)data.Length);
            s.Write(length);
            byte[] typeBytes = Encoding.ASCII.GetBytes(type);
            s.Write(typeBytes);
            s.Write(data);
            uint crc = Crc(Crc(0xFFFFFFFFu, typeBytes), data) ^ 0xFFFFFFFFu;
            var crcBytes = new byte[4];
            WriteBigEndian(crcBytes, 0, crc);
            s.Write(crcBytes);
        }

        static uint Crc(uint crc, byte[] data)
        {
            foreach (byte b in data)
            {
                crc ^= b;
                for (int k = 0; k < 8; k++)
                    crc = (crc & 1) != 0 ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
            }
            return crc;
        }

        static void WriteBigEndian(byte[] b, int at, uint v)
        {
            b[at] = (byte)(v >> 24);
            b[at + 1] = (byte)(v >> 16);
            b[at + 2] = (byte)(v >> 8);
            b[at + 3] = (byte)v;
        }
    }
}
