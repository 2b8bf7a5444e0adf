using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Reflection.Emit;
using System.Reflection.Metadata;
using System.Reflection.Metadata.Ecma335;
using System.Reflection.PortableExecutable;
using System.Runtime.InteropServices;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The instructions in a compiled method's IL that put a new object on the managed heap each time they run
    /// (ECMA-335 partition III): newarr, box, newobj of a class (a struct's newobj does not), calls that build strings
    /// (String.Concat, String.Format, interpolated-string handlers), and GetEnumerator through IEnumerable&lt;T&gt;,
    /// which boxes a List's struct enumerator. Excepted is the delegate of a lambda that captures nothing: the
    /// compiler builds it once and keeps it in a static field ("newobj; dup; stsfld"). Calls are not followed: what
    /// Unity's own API allocates inside is not seen here. FieldsUsedBy lists the fields a method reads and writes.
    /// </summary>
    public sealed class IlAllocations : IDisposable
    {
        static readonly Dictionary<short, OpCode> OpCodesByValue = typeof(OpCodes).GetFields(BindingFlags.Public | BindingFlags.Static)
            .Select(f => (OpCode)f.GetValue(null)).ToDictionary(o => o.Value);

        readonly PEReader pe;
        readonly MetadataReader reader;
        readonly MetadataLoadContext context;

        /// <summary>Reads `assembly`, resolving the types it references from the dlls beside it.</summary>
        public IlAllocations(string assembly)
        {
            pe = new PEReader(File.OpenRead(assembly));
            reader = pe.GetMetadataReader();
            var paths = Directory.GetFiles(Path.GetDirectoryName(assembly), "*.dll").Concat(Directory.GetFiles(RuntimeEnvironment.GetRuntimeDirectory(), "*.dll"))
                .GroupBy(Path.GetFileName).Select(g => g.First());
            context = new MetadataLoadContext(new PathAssemblyResolver(paths));
        }

        public void Dispose()
        {
            context.Dispose();
            pe.Dispose();
        }

        /// <summary>The allocating instructions of each method `name` of type `fullName` ("Ns.Outer+Inner"), and of the
        /// lambdas the compiler moved out of it into its nested closure types; one line per instruction.</summary>
        public List<string> In(string fullName, string name)
        {
            TypeDefinitionHandle type = Find(fullName);
            var methods = reader.GetTypeDefinition(type).GetMethods().Where(m => reader.GetString(reader.GetMethodDefinition(m).Name) == name).ToList();
            if (methods.Count == 0) throw new ArgumentException($"{fullName} has no method {name}");
            // The compiler names a lambda's method "<Outer>b__N_M" in a nested "<>c" or "<>c__DisplayClass" type.
            foreach (TypeDefinitionHandle nested in reader.GetTypeDefinition(type).GetNestedTypes())
                methods.AddRange(reader.GetTypeDefinition(nested).GetMethods()
                    .Where(m => reader.GetString(reader.GetMethodDefinition(m).Name).StartsWith($"<{name}>", StringComparison.Ordinal)));
            return methods.SelectMany(m => Scan(m).Select(a => $"{fullName}.{reader.GetString(reader.GetMethodDefinition(m).Name)}: {a}")).ToList();
        }

        TypeDefinitionHandle Find(string fullName)
        {
            string[] names = fullName.Split('+');
            foreach (TypeDefinitionHandle h in reader.TypeDefinitions)
            {
                TypeDefinition t = reader.GetTypeDefinition(h);
                if (t.GetDeclaringType().IsNil && Name(t) == names[0])
                {
                    TypeDefinitionHandle found = h;
                    foreach (string inner in names.Skip(1))
                        found = reader.GetTypeDefinition(found).GetNestedTypes().Single(n => reader.GetString(reader.GetTypeDefinition(n).Name) == inner);
                    return found;
                }
            }
            throw new ArgumentException($"no type {fullName}");
        }

        string Name(TypeDefinition t) =>
            (t.Namespace.IsNil ? "" : reader.GetString(t.Namespace) + ".") + reader.GetString(t.Name);

        /// <summary>
        /// The fields each method `name` of type `fullName` loads ("ld Type::field": ldfld, ldflda, ldsfld, ldsflda) and
        /// stores ("st Type::field": stfld, stsfld), e.g. to see that a conversion reads and writes every field it should.
        /// </summary>
        public HashSet<string> FieldsUsedBy(string fullName, string name)
        {
            var used = new HashSet<string>(StringComparer.Ordinal);
            foreach (MethodDefinitionHandle m in reader.GetTypeDefinition(Find(fullName)).GetMethods().Where(m => reader.GetString(reader.GetMethodDefinition(m).Name) == name))
                foreach (var (op, token) in Decode(m))
                {
                    bool load = op == OpCodes.Ldfld || op == OpCodes.Ldflda || op == OpCodes.Ldsfld || op == OpCodes.Ldsflda;
                    if (!load && op != OpCodes.Stfld && op != OpCodes.Stsfld) continue;
                    EntityHandle field = MetadataTokens.EntityHandle(token);
                    string fieldName = field.Kind == HandleKind.FieldDefinition
                        ? $"{TypeName(reader.GetFieldDefinition((FieldDefinitionHandle)field).GetDeclaringType())}::{reader.GetString(reader.GetFieldDefinition((FieldDefinitionHandle)field).Name)}"
                        : $"{TypeName(reader.GetMemberReference((MemberReferenceHandle)field).Parent)}::{reader.GetString(reader.GetMemberReference((MemberReferenceHandle)field).Name)}";
                    used.Add((load ? "ld " : "st ") + fieldName);
                }
            return used;
        }

        List<(OpCode op, int token)> Decode(MethodDefinitionHandle method)
        {
            var instructions = new List<(OpCode op, int token)>();
            MethodDefinition definition = reader.GetMethodDefinition(method);
            if (definition.RelativeVirtualAddress == 0) return instructions;
            byte[] il = pe.GetMethodBody(definition.RelativeVirtualAddress).GetILBytes();
            for (int i = 0; i < il.Length;)
            {
                short value = il[i] == 0xFE ? (short)(0xFE00 | il[i + 1]) : il[i];
                i += il[i] == 0xFE ? 2 : 1;
                OpCode op = OpCodesByValue[value];
                int token = 0;
                switch (op.OperandType)
                {
                    case OperandType.InlineNone: break;
                    case OperandType.ShortInlineBrTarget: case OperandType.ShortInlineI: case OperandType.ShortInlineVar: i += 1; break;
                    case OperandType.InlineVar: i += 2; break;
                    case OperandType.InlineI8: case OperandType.InlineR: i += 8; break;
                    case OperandType.InlineSwitch: i += 4 + 4 * BitConverter.ToInt32(il, i); break;
                    default: token = BitConverter.ToInt32(il, i); i += 4; break;
                }
                instructions.Add((op, token));
            }
            return instructions;
        }

        IEnumerable<string> Scan(MethodDefinitionHandle method)
        {
            List<(OpCode op, int token)> instructions = Decode(method);
            for (int k = 0; k < instructions.Count; k++)
            {
                var (op, token) = instructions[k];
                if (op == OpCodes.Newarr || op == OpCodes.Box)
                    yield return $"{op.Name} {TypeName(MetadataTokens.EntityHandle(token))}";
                else if (op == OpCodes.Newobj)
                {
                    EntityHandle type = DeclaringType(MetadataTokens.EntityHandle(token));
                    bool cachedOnce = k + 2 < instructions.Count && instructions[k + 1].op == OpCodes.Dup && instructions[k + 2].op == OpCodes.Stsfld;
                    if (!IsValueType(type) && !cachedOnce) yield return $"newobj {TypeName(type)}";
                }
                else if (op == OpCodes.Call || op == OpCodes.Callvirt)
                {
                    EntityHandle callee = MetadataTokens.EntityHandle(token);
                    string declaring = TypeName(DeclaringType(callee)), called = MethodName(callee);
                    if ((declaring == "System.String" && (called == "Concat" || called == "Format" || called == "Join"))
                        || declaring.StartsWith("System.Runtime.CompilerServices.DefaultInterpolatedStringHandler", StringComparison.Ordinal)
                        || (declaring.StartsWith("System.Collections.Generic.IEnumerable`1", StringComparison.Ordinal) && called == "GetEnumerator"))
                        yield return $"{op.Name} {declaring}::{called}";
                }
            }
        }

        EntityHandle DeclaringType(EntityHandle member) => member.Kind switch
        {
            HandleKind.MethodDefinition => reader.GetMethodDefinition((MethodDefinitionHandle)member).GetDeclaringType(),
            HandleKind.MemberReference => reader.GetMemberReference((MemberReferenceHandle)member).Parent,
            HandleKind.MethodSpecification => DeclaringType(reader.GetMethodSpecification((MethodSpecificationHandle)member).Method),
            _ => throw new NotSupportedException(member.Kind.ToString()),
        };

        string MethodName(EntityHandle member) => member.Kind switch
        {
            HandleKind.MethodDefinition => reader.GetString(reader.GetMethodDefinition((MethodDefinitionHandle)member).Name),
            HandleKind.MemberReference => reader.GetString(reader.GetMemberReference((MemberReferenceHandle)member).Name),
            HandleKind.MethodSpecification => MethodName(reader.GetMethodSpecification((MethodSpecificationHandle)member).Method),
            _ => throw new NotSupportedException(member.Kind.ToString()),
        };

        string TypeName(EntityHandle type)
        {
            switch (type.Kind)
            {
                case HandleKind.TypeDefinition:
                {
                    TypeDefinition t = reader.GetTypeDefinition((TypeDefinitionHandle)type);
                    return t.GetDeclaringType().IsNil ? Name(t) : TypeName(t.GetDeclaringType()) + "+" + reader.GetString(t.Name);
                }
                case HandleKind.TypeReference:
                {
                    TypeReference t = reader.GetTypeReference((TypeReferenceHandle)type);
                    string name = reader.GetString(t.Name);
                    if (t.ResolutionScope.Kind == HandleKind.TypeReference) return TypeName(t.ResolutionScope) + "+" + name;
                    return (t.Namespace.IsNil ? "" : reader.GetString(t.Namespace) + ".") + name;
                }
                case HandleKind.TypeSpecification:
                {
                    // A generic instantiation: GENERICINST (0x15), CLASS or VALUETYPE, then the generic type's token.
                    BlobReader blob = reader.GetBlobReader(reader.GetTypeSpecification((TypeSpecificationHandle)type).Signature);
                    if (blob.ReadByte() != 0x15) return "(type specification)";
                    blob.ReadByte();
                    return TypeName(blob.ReadTypeHandle());
                }
                default: return type.Kind.ToString();
            }
        }

        bool IsValueType(EntityHandle type)
        {
            switch (type.Kind)
            {
                case HandleKind.TypeDefinition:
                {
                    EntityHandle baseType = reader.GetTypeDefinition((TypeDefinitionHandle)type).BaseType;
                    string name = baseType.IsNil ? "" : TypeName(baseType);
                    return name == "System.ValueType" || name == "System.Enum";
                }
                case HandleKind.TypeSpecification:
                {
                    BlobReader blob = reader.GetBlobReader(reader.GetTypeSpecification((TypeSpecificationHandle)type).Signature);
                    return blob.ReadByte() == 0x15 && blob.ReadByte() == 0x11;
                }
                case HandleKind.TypeReference:
                {
                    TypeReferenceHandle h = (TypeReferenceHandle)type;
                    while (reader.GetTypeReference(h).ResolutionScope.Kind == HandleKind.TypeReference)
                        h = (TypeReferenceHandle)reader.GetTypeReference(h).ResolutionScope;
                    var scope = (AssemblyReferenceHandle)reader.GetTypeReference(h).ResolutionScope;
                    Assembly assembly = context.LoadFromAssemblyName(reader.GetAssemblyReference(scope).GetAssemblyName());
                    return assembly.GetType(TypeName(type), true).IsValueType;
                }
                default: throw new NotSupportedException(type.Kind.ToString());
            }
        }
    }
}
